// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "sudodem/Scene.hpp"

namespace sudodem {

class ComponentFactory;
class Diagnostics;
class Simulation;

/// The checkpoint file (.sdck), format version 2: a 64-byte header (signature, format
/// version, kernel ABI, chunk size, file size, uncompressed size, chunk count, CRC-32 of the
/// header) and a byte stream cut into chunks of at most `chunkSize` bytes, each deflated on
/// its own with its sizes and CRC-32 in front. The stream holds a CBOR metadata document
/// (scene, counters, materials, engines), then the body arrays as raw little-endian values,
/// then one binary record per contact. Every size is checked against the file before
/// anything is allocated and every chunk against its CRC before it is inflated, so a
/// damaged, truncated or foreign file is refused (InputError) without reading it whole.
/// Written and read in a stream, through a temporary file and a rename.
class CheckpointFile {
 public:
  static constexpr std::uint32_t kFormatVersion = 2;
  static constexpr std::size_t kHeaderSize = 64;
  /// Larger files are refused before reading (the 200 000 spheres of the benchmark take
  /// some 100 MB).
  static constexpr std::uint64_t kMaxFileSize = std::uint64_t{64} << 30;

  static void write(const std::filesystem::path& file, const Simulation& sim);
  /// The decoded checkpoint: its metadata document with the body arrays and the contact
  /// records as binary values, checked (finite positions, dt > 0, ...). InputError naming
  /// `file` and what is wrong.
  static nlohmann::json read(const std::filesystem::path& file);

  /// The same through memory (tests).
  static std::string encode(const Simulation& sim);
  static nlohmann::json decode(std::string_view bytes, const std::string& fileName);

  /// Appends the checkpoint's bodies to `scene` (shapes rebuilt from their parameters;
  /// every array restored exactly). Material indices are kept. Problems go to `diag` at
  /// `pointer`.
  static void restoreBodies(const nlohmann::json& ckpt, Scene& scene, ComponentFactory& factory,
                            const std::string& pointer);
  /// Re-creates the contacts in their saved order, resolving their functors from the
  /// simulation's dispatch tables and loading geometry and physics history.
  static void restoreContacts(const nlohmann::json& ckpt, Simulation& sim, Diagnostics& diag,
                              const std::string& pointer);
};

}  // namespace sudodem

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

/// The checkpoint file (.sdck): a fixed header (magic, format version, kernel ABI, sizes,
/// CRC-32) followed by the zlib-compressed CBOR of the complete state. CBOR keeps every
/// double exact; the sizes and the CRC detect truncated or damaged files before anything
/// is decoded. Written atomically (temporary file and rename).
class CheckpointFile {
 public:
  static constexpr std::uint32_t kFormatVersion = 1;
  static constexpr std::size_t kHeaderSize = 40;

  /// The whole state of a simulation, as the payload of a checkpoint.
  static nlohmann::json capture(const Simulation& sim);
  static std::string encode(const nlohmann::json& payload);
  /// InputError naming `fileName` and what is wrong (not a checkpoint, truncated, damaged,
  /// another format version or kernel ABI).
  static nlohmann::json decode(std::string_view bytes, const std::string& fileName);

  static void write(const std::filesystem::path& file, const Simulation& sim);
  static nlohmann::json read(const std::filesystem::path& file);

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

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace sudodem {

/// SHA-256 (FIPS 180-4), for the plugin fingerprints in provenance.json.
class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t size);
  std::array<std::uint8_t, 32> digest();
  std::string hexDigest();

  static std::string ofString(std::string_view s);
  /// Empty string if the file cannot be read.
  static std::string ofFile(const std::filesystem::path& p);

 private:
  void block(const std::uint8_t* p);
  std::array<std::uint32_t, 8> h_;
  std::array<std::uint8_t, 64> buf_{};
  std::size_t bufLen_ = 0;
  std::uint64_t total_ = 0;
};

}  // namespace sudodem

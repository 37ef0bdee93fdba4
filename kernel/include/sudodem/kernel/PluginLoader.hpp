// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace sudodem {

class Registry;

struct PluginRecord {
  std::string name, version, vcsId, description, buildKey, sha256;
  std::filesystem::path file;
  std::uint32_t abiMajor = 0, abiMinor = 0;
};

/// Finds, checks and loads plugins. A plugin's manifest is located in the file's symbol
/// table before the library is mapped; its ABI and build key are checked before its
/// register function runs. Plugins are never unloaded.
class PluginLoader {
 public:
  PluginLoader();
  ~PluginLoader();
  PluginLoader(const PluginLoader&) = delete;
  PluginLoader& operator=(const PluginLoader&) = delete;

  /// Loads every libsudodem_*.so in `dirs`, in order; the first plugin of a given name wins.
  /// `only`, if not empty, restricts loading to those plugin names. Throws InputError.
  void loadDirectories(const std::vector<std::filesystem::path>& dirs, Registry& registry,
                       const std::set<std::string>& only = {});
  /// Loads one file. Throws InputError naming the file and the fix.
  void loadFile(const std::filesystem::path& file, Registry& registry);

  const std::vector<PluginRecord>& loaded() const { return records_; }
  const PluginRecord* find(const std::string& name) const;

 private:
  std::vector<PluginRecord> records_;
};

}  // namespace sudodem

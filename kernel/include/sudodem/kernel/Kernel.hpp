// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sudodem/kernel/PluginLoader.hpp"
#include "sudodem/kernel/Registry.hpp"
#include "sudodem/kernel/Simulation.hpp"

namespace sudodem {

/// One kernel instance: its registry (no global singleton) and the plugins loaded into it.
class Kernel {
 public:
  Kernel();

  Registry& registry() { return registry_; }
  const Registry& registry() const { return registry_; }
  const PluginLoader& plugins() const { return loader_; }

  /// The plugin search path: explicit dirs, then $SUDODEM_PLUGIN_PATH, then the staged or
  /// installed lib/sudodem/plugins next to the running executable.
  static std::vector<std::filesystem::path> pluginSearchPath(const std::vector<std::filesystem::path>& explicitDirs);

  void loadPlugins(const std::vector<std::filesystem::path>& dirs, const std::set<std::string>& only = {});

  /// Loads and checks a scene document (InputError on any problem).
  std::unique_ptr<Simulation> loadScene(const nlohmann::json& doc, const std::string& fileName) const;
  /// Rebuilds a simulation from a decoded checkpoint (sudodem-run --resume), ready to continue.
  std::unique_ptr<Simulation> resume(const nlohmann::json& checkpoint, const std::string& fileName) const;
  /// Kernel and plugin versions, recorded in checkpoints.
  nlohmann::json checkpointInfo() const;

  /// provenance.json: versions, plugin fingerprints, threads, seed, the resolved scene.
  nlohmann::json provenance(const Simulation& sim) const;

 private:
  Registry registry_;
  PluginLoader loader_;
};

}  // namespace sudodem

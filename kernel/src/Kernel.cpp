// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/Kernel.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <ctime>

#include "sudodem/Abi.hpp"
#include "sudodem/kernel/ActionRunner.hpp"
#include "sudodem/kernel/CheckpointAction.hpp"
#include "sudodem/kernel/DeleteOutsideWalls.hpp"
#include "sudodem/kernel/InteractionLoop.hpp"
#include "sudodem/kernel/SceneLoader.hpp"
#include "sudodem/kernel/SetFriction.hpp"
#include "sudodem/kernel/ZeroVelocities.hpp"

namespace sudodem {

namespace fs = std::filesystem;

Kernel::Kernel() {
  registry_.setCurrentPlugin("core");
  registry_.add<InteractionLoop>();
  registry_.add<ActionRunner>();
  registry_.add<ZeroVelocities>();
  registry_.add<DeleteOutsideWalls>();
  registry_.add<SetFriction>();
  registry_.add<CheckpointAction>();
}

std::vector<fs::path> Kernel::pluginSearchPath(const std::vector<fs::path>& explicitDirs) {
  std::vector<fs::path> dirs = explicitDirs;
  if (const char* env = std::getenv("SUDODEM_PLUGIN_PATH")) {
    std::string s = env;
    std::size_t start = 0;
    while (start <= s.size()) {
      std::size_t end = s.find(':', start);
      if (end == std::string::npos) end = s.size();
      if (end > start) dirs.emplace_back(s.substr(start, end - start));
      start = end + 1;
    }
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "lib" / "sudodem" / "plugins");
  return dirs;
}

void Kernel::loadPlugins(const std::vector<fs::path>& dirs, const std::set<std::string>& only) {
  loader_.loadDirectories(dirs, registry_, only);
}

std::unique_ptr<Simulation> Kernel::loadScene(const nlohmann::json& doc, const std::string& fileName) const {
  auto sim = SceneLoader(registry_).load(doc, fileName);
  sim->checkpointInfo = checkpointInfo();
  return sim;
}

std::unique_ptr<Simulation> Kernel::resume(const nlohmann::json& checkpoint, const std::string& fileName) const {
  auto sim = SceneLoader(registry_).resume(checkpoint, fileName);
  sim->checkpointInfo = checkpointInfo();
  return sim;
}

nlohmann::json Kernel::checkpointInfo() const {
  nlohmann::json info;
  info["kernel"] = {{"version", kernelVersion()}, {"vcsId", kernelVcsId()}};
  nlohmann::json plugins = nlohmann::json::array();
  for (const auto& r : loader_.loaded())
    plugins.push_back({{"name", r.name}, {"version", r.version}, {"vcsId", r.vcsId}});
  info["plugins"] = plugins;
  return info;
}

nlohmann::json Kernel::provenance(const Simulation& sim) const {
  nlohmann::json p;
  p["kernel"] = {{"version", kernelVersion()},
                 {"vcsId", kernelVcsId()},
                 {"abi", std::to_string(kernelAbiMajor()) + "." + std::to_string(kernelAbiMinor())},
                 {"buildKey", kernelBuildKey()}};
  nlohmann::json plugins = nlohmann::json::array();
  for (const auto& r : loader_.loaded()) {
    plugins.push_back({{"name", r.name},
                       {"version", r.version},
                       {"vcsId", r.vcsId},
                       {"file", r.file.string()},
                       {"sha256", r.sha256},
                       {"abi", std::to_string(r.abiMajor) + "." + std::to_string(r.abiMinor)}});
  }
  p["plugins"] = plugins;
  p["threads"] = sim.scene.threads;
  p["seed"] = sim.scene.seed;
  p["sceneFile"] = sim.scene.sceneFile.string();
  char host[256] = {0};
  if (::gethostname(host, sizeof(host) - 1) == 0) p["host"] = host;
  const std::time_t now = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  p["created"] = buf;
  // What the dispatch tables picked (also when the scene left the functor lists out).
  nlohmann::json dispatch = nlohmann::json::array();
  std::string lines = sim.dispatcher.describe(sim.scene), line;
  for (char ch : lines) {
    if (ch == '\n') {
      dispatch.push_back(line);
      line.clear();
    } else {
      line += ch;
    }
  }
  p["dispatch"] = dispatch;
  p["scene"] = sim.resolved;
  return p;
}

}  // namespace sudodem

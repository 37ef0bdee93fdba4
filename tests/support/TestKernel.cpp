// SPDX-License-Identifier: GPL-3.0-or-later
#include "TestKernel.hpp"

#include <unistd.h>

#include "sudodem/kernel/SceneLoader.hpp"

namespace sudodem::test {

namespace fs = std::filesystem;

Kernel& stagedKernel() {
  static Kernel* k = [] {
    auto* kernel = new Kernel();
    kernel->loadPlugins({SUDODEM_STAGED_PLUGIN_DIR});
    return kernel;
  }();
  return *k;
}

fs::path freshTempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sudodem-test-" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::unique_ptr<Simulation> loadScene(const nlohmann::json& doc, const std::string& name) {
  auto sim = stagedKernel().loadScene(doc, name + ".json");
  sim->scene.outputDir = freshTempDir(name);
  return sim;
}

nlohmann::json readSourceScene(const std::string& relativePath) {
  return SceneLoader::readFile(fs::path(SUDODEM_SOURCE_DIR) / relativePath);
}

}  // namespace sudodem::test

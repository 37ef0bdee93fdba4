// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "sudodem/kernel/Kernel.hpp"
#include "sudodem/kernel/Simulation.hpp"

namespace sudodem::test {

/// A kernel with the staged plugins of this build tree loaded (shared by a test binary).
Kernel& stagedKernel();

/// Loads a scene document with the staged plugins; output goes to a fresh temporary dir.
std::unique_ptr<Simulation> loadScene(const nlohmann::json& doc, const std::string& name = "test-scene");
/// Reads a scene file of the source tree (relative to the repository root).
nlohmann::json readSourceScene(const std::string& relativePath);
/// A fresh empty directory under the system's temporary directory.
std::filesystem::path freshTempDir(const std::string& name);

}  // namespace sudodem::test

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "sudodem/kernel/Registry.hpp"
#include "sudodem/kernel/Simulation.hpp"

namespace sudodem {

/// Reads a scene document (docs/user-guide.md, "The scene file") into a Simulation. Every problem is
/// collected with its JSON pointer and thrown together as one InputError. The document's
/// keys are checked against SceneSchema; VariableResolver, BodyBuilder and StageParser read
/// the parts that need the scene built so far, in the order that makes it exist.
class SceneLoader {
 public:
  explicit SceneLoader(const Registry& registry) : registry_(registry) {}

  std::unique_ptr<Simulation> load(const nlohmann::json& doc, const std::string& fileName) const;
  /// Rebuilds the simulation a decoded checkpoint holds, ready to continue (--resume).
  std::unique_ptr<Simulation> resume(const nlohmann::json& checkpoint, const std::string& fileName) const;

  /// Parses JSON text within JsonReader's limits; a syntax error, a number out of range or
  /// too deep a nesting becomes an InputError with line and column.
  static nlohmann::json parse(const std::string& text, const std::string& fileName);
  /// Reads and parses a scene file (InputError if it is missing, unreadable, not a regular
  /// file or larger than JsonReader::kMaxFileBytes).
  static nlohmann::json readFile(const std::filesystem::path& file);

 private:
  std::unique_ptr<Simulation> build(const nlohmann::json& doc, const std::string& fileName,
                                    const nlohmann::json* resumeFrom) const;
  const Registry& registry_;
};

}  // namespace sudodem

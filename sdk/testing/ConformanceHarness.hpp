// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sudodem/Functors.hpp"
#include "sudodem/kernel/Kernel.hpp"

namespace sudodem::conformance {

/// The plugin under test, loaded into a kernel with the plugins it builds on, and a way to
/// build any registered component from its schema defaults plus the plugin's samples.
///
/// Samples file (JSON, optional): {"samples": {"<Type>": {params...}, ...}} supplies
/// required parameters (a Sphere's radius) or values that make a better test (a
/// superquadric's semi-axes); every other parameter keeps its default.
class ConformanceHarness {
 public:
  ConformanceHarness(const std::filesystem::path& pluginFile, const std::vector<std::filesystem::path>& searchPath,
                     const std::filesystem::path& samplesFile);

  const Registry& registry() const { return kernel_.registry(); }
  /// Name of the plugin under test (from its manifest).
  const std::string& pluginName() const { return plugin_; }
  /// The types that plugin registered, by name.
  std::vector<const TypeInfo*> types() const;

  /// {"type": name} with the sample's parameters merged in.
  nlohmann::json spec(const std::string& type) const;
  /// A registered type of `kind` for the dispatch name `name`: the type itself, or one that
  /// stands in for it (an SDK interface such as SphereShape), the plugin's own first.
  std::string concrete(Kind kind, const std::string& name) const;
  bool hasSample(const std::string& type) const;

  /// Builds a component; on failure returns null and sets `problems`.
  std::shared_ptr<Component> build(Kind kind, const nlohmann::json& spec, nlohmann::json* filled,
                                   std::string* problems) const;

  /// The law and Ip2 to pair with an Ig2: a law whose geometry type the Ig2 produces and
  /// an Ip2 that makes a physics type the law takes (functors of the plugin under test
  /// first). Empty if the loaded plugins have none.
  struct Chain {
    const TypeInfo* ip2 = nullptr;
    const TypeInfo* law = nullptr;
  };
  std::vector<Chain> chainsFor(const TypeInfo& ig2) const;

 private:
  Kernel kernel_;
  std::string plugin_;
  nlohmann::json samples_ = nlohmann::json::object();
};

}  // namespace sudodem::conformance

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sudodem/Generator.hpp"
#include "sudodem/Scene.hpp"
#include "sudodem/kernel/ComponentFactory.hpp"

namespace sudodem {

/// Builds a scene's `bodies` (listed ones and generators' templates) into its BodyStore.
/// It is the generators' GeneratorContext: a template is validated and evaluated anew for
/// every body it makes, because its expressions may draw random numbers per body.
class BodyBuilder : public GeneratorContext {
 public:
  BodyBuilder(ComponentFactory& f, Scene& scene, const std::map<std::string, int>& materialLabels, Rng& rng)
      : f_(f), scene_(scene), labels_(materialLabels), rng_(rng) {}

  /// Every entry of `bodies` at `pointer`; `resolved` (the same array) gets each entry with
  /// its defaults written out, for provenance.
  void buildAll(const nlohmann::json& bodies, const std::string& pointer, nlohmann::json& resolved);

  /// One body from `spec`, `offset` added to its position; -1 after reporting its problems.
  BodyId build(const nlohmann::json& spec, const std::string& pointer, const Vector3r& offset, bool isTemplate,
               nlohmann::json* filled = nullptr);

  /// One body from the template `spec` (at `pointer`), `offset` added to its position, with `vars` in scope for its
  /// expressions only; -1 after reporting its problems. For templates outside a generator
  /// entry: the prototypes of engines that add bodies, and those engines' bodies at run time.
  BodyId buildTemplate(const nlohmann::json& spec, const std::string& pointer, const Vector3r& offset,
                       const Variables& vars);
  /// The registry's shape type names: build() then sets each body's dispatch index itself
  /// (the loader sets them for the scene's bodies all at once).
  void setShapeNames(const std::vector<std::string>* names) { shapeNames_ = names; }

  BodyId emit(const Vector3r& offset, const Variables& vars) override;
  double lastBoundingRadius() const override { return lastRadius_; }
  void retractLast() override;
  Rng& rng() override { return rng_; }
  int dimension() const override { return scene_.dimension; }

 private:
  struct Aborted {};
  void generate(const nlohmann::json& spec, const std::string& pointer, nlohmann::json& resolved);
  /// Generator variables (i, j, k, n ...) exist only inside their generator's template.
  void endGenerator();
  Quaternionr randomOrientation();
  Quaternionr randomTurnAboutZ();
  /// Whether the shape fits the scene's dimension; reports at the body's shape if not.
  bool fitsScene(const Shape& shape, const nlohmann::json& spec, const std::string& pointer);
  std::optional<std::uint8_t> parseDofs(const nlohmann::json& v, const std::string& pointer);
  std::optional<int> materialIndex(const nlohmann::json& v, const std::string& pointer);

  ComponentFactory& f_;
  Scene& scene_;
  const std::map<std::string, int>& labels_;
  Rng& rng_;
  const nlohmann::json* template_ = nullptr;
  std::string templatePtr_;
  std::map<std::string, std::optional<double>> shadowed_;
  double lastRadius_ = 0;
  const std::vector<std::string>* shapeNames_ = nullptr;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sudodem/BodySource.hpp"
#include "sudodem/Declaration.hpp"
#include "sudodem/Generator.hpp"
#include "sudodem/PeriodicEngine.hpp"
#include "sudodem/Rng.hpp"

namespace sudodem {

/// Deposits bodies layer by layer while the scene runs (SudoDEM's Addlayer of example 4):
/// every period it places up to `count` bodies built from a body template at random,
/// non-overlapping positions in a slab above the current top of the packing (or in a fixed
/// box), until `total` are in; then it goes dead and raises "<label>.done".
class LayerInserter final : public PeriodicEngine, public BodySource {
 public:
  static constexpr const char* kTypeName = "LayerInserter";
  static constexpr const char* kTypeDoc =
      "Adds bodies while the scene runs: every period up to 'count' bodies from a body template at random "
      "non-overlapping positions in a slab above the top of the packing (or in a fixed box), until 'total'; then "
      "dead, raising the event named after its label (dep.done for the label dep). The template may use n, layer and "
      "i.";
  static void declare(Declaration<LayerInserter>& d);
  void configure() override;

  void setup(Scene& scene) override;
  void run(Scene& scene) override;
  void saveState(nlohmann::json& out) const override;
  void loadState(const nlohmann::json& in) override;
  std::vector<Template> bodyTemplates() const override;

  /// The obstacles a candidate is tested against: existing bodies near the region.
  struct Obstacle {
    Vector3r lo, hi;   ///< AABB (unbounded shapes)
    Vector3r centre;   ///< bounding sphere (bounded shapes)
    Real radius = -1;  ///< < 0: test the AABB
  };

  long long inserted() const { return inserted_; }
  long long calls() const { return calls_; }
  long long lastPlaced() const { return lastPlaced_; }
  Real lastFloor() const { return lastFloor_; }
  /// The event raised when `total` is reached.
  std::string doneEvent() const;

 private:
  /// The highest point of the non-fixed bodies along the vertical axis; `floor` if none.
  Real topOf(const Scene& scene, int vertical, Real floor) const;
  std::vector<Obstacle> obstacles(Scene& scene, const Vector3r& lo, const Vector3r& hi) const;

  nlohmann::json body_;
  long long count_ = 1;
  long long total_ = 1;
  Vector3r min_ = Vector3r::Zero(), max_ = Vector3r::Zero();
  Real height_ = 0;
  Real gap_ = 0;
  long long maxAttempts_ = 10000;
  long long seed_ = -1;

  // Run state (checkpointed).
  Rng rng_;
  long long inserted_ = 0;
  long long calls_ = 0;
  bool seeded_ = false;
  // For recorders and tests only.
  long long lastPlaced_ = 0;
  Real lastFloor_ = 0;

  std::unique_ptr<GeneratorContext> ctx_;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Declaration.hpp"
#include "sudodem/Generator.hpp"

namespace sudodem {

/// Places `count` bodies at uniformly random positions in an axis-aligned box, optionally
/// keeping a gap between their bounding spheres (random sequential addition).
class RandomBox final : public Generator {
 public:
  static constexpr const char* kTypeName = "RandomBox";
  static constexpr const char* kTypeDoc =
      "Bodies at uniformly random positions in a box, with overlaps allowed or a minimum gap between bounding "
      "spheres; the body template may use n.";
  static void declare(Declaration<RandomBox>& d);
  void configure() override;

  void generate(GeneratorContext& ctx) const override;
  long long plannedBodies(int dimension) const override;

 private:
  long long count_ = 1;
  Vector3r min_ = Vector3r::Zero(), max_ = Vector3r::Zero();
  Real minGap_ = -1;
  long long maxAttempts_ = 1000;
  bool keepInside_ = true;
};

}  // namespace sudodem

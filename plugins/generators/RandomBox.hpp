// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Generator.hpp"

namespace sudodem {

/// Places `count` bodies at uniformly random positions in an axis-aligned box, optionally
/// keeping a gap between their bounding spheres (random sequential addition).
class RandomBox : public Generator {
 public:
  explicit RandomBox(const Params& p);
  static Schema schema();

  void generate(GeneratorContext& ctx) const override;

 private:
  long long count_;
  Vector3r min_, max_;
  Real minGap_;
  long long maxAttempts_;
  bool keepInside_;
};

}  // namespace sudodem

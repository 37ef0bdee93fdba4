// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Material.hpp"

namespace sudodem {

/// YADE's elastic-frictional material: contact stiffness from Young's modulus and radii.
class FrictMat : public Material {
 public:
  explicit FrictMat(const Params& p);
  static Schema schema();
  bool setFrictionAngle(Real radians) override {
    frictionAngle = radians;
    return true;
  }

  Real young, poisson, frictionAngle;
};

}  // namespace sudodem

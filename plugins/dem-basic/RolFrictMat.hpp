// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Material.hpp"

namespace sudodem {

/// SudoDEM's material for spheres with rolling resistance: stiffnesses given directly.
class RolFrictMat : public Material {
 public:
  explicit RolFrictMat(const Params& p);
  static Schema schema();
  bool setFrictionAngle(Real radians) override {
    frictionAngle = radians;
    return true;
  }

  Real Kn, Ks, frictionAngle, alphaKr, alphaKtw, etaRoll, etaTwist;
};

}  // namespace sudodem

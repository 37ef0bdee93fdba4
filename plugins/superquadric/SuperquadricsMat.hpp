// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Material.hpp"

namespace sudodem {

/// SudoDEM's material of non-spherical particles: explicit contact stiffnesses, friction
/// and viscous damping ratios.
class SuperquadricsMat : public Material {
 public:
  explicit SuperquadricsMat(const Params& p);
  static Schema schema();
  bool setFrictionAngle(Real radians) override {
    frictionAngle = radians;
    return true;
  }

  Real Kn, Ks, frictionAngle, betan, betas;
};

}  // namespace sudodem

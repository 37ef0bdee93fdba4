// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <numbers>

#include "sudodem/Material.hpp"

namespace sudodem {

/// SudoDEM's material for spheres with rolling resistance: stiffnesses given directly.
class RolFrictMat final : public Material {
 public:
  static constexpr const char* kTypeName = "RolFrictMat";
  static constexpr const char* kTypeDoc = "SudoDEM's sphere material with explicit stiffnesses and rolling resistance.";
  static void declare(Declaration<RolFrictMat>& d);
  bool setFrictionAngle(Real radians) override {
    frictionAngle = radians;
    return true;
  }

  Real Kn = 1e7, Ks = 1e7, frictionAngle = 0.5, alphaKr = 2, alphaKtw = 2, etaRoll = -1;
};

}  // namespace sudodem

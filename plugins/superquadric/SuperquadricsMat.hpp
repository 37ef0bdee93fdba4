// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <numbers>

#include "sudodem/Material.hpp"

namespace sudodem {

/// SudoDEM's material of non-spherical particles: explicit contact stiffnesses, friction
/// and viscous damping ratios.
class SuperquadricsMat final : public Material {
 public:
  static constexpr const char* kTypeName = "SuperquadricsMat";
  static constexpr const char* kTypeDoc =
      "SudoDEM's material for non-spherical particles: Kn, Ks, friction angle, viscous damping ratios betan, betas.";
  static void declare(Declaration<SuperquadricsMat>& d) {
    d.real("Kn", &SuperquadricsMat::Kn, 1e8,
           "normal contact stiffness; a particle pair takes the harmonic mean 2 Kn1 Kn2/(Kn1 + Kn2)")
        .min(0, true)
        .units("N/m");
    d.real("Ks", &SuperquadricsMat::Ks, 1e5, "tangential contact stiffness; a particle pair takes the harmonic mean")
        .min(0)
        .units("N/m");
    d.real("frictionAngle", &SuperquadricsMat::frictionAngle, 0.5,
           "friction angle; a particle pair takes the smaller one")
        .range(0, std::numbers::pi / 2)
        .units("rad");
    d.real("betan", &SuperquadricsMat::betan, 0,
           "normal viscous damping as a fraction of critical; a pair takes the larger one")
        .range(0, 1);
    d.real("betas", &SuperquadricsMat::betas, 0,
           "tangential viscous damping as a fraction of critical; a pair takes the larger one")
        .range(0, 1);
  }
  bool setFrictionAngle(Real radians) override {
    frictionAngle = radians;
    return true;
  }

  Real Kn = 1e8, Ks = 1e5, frictionAngle = 0.5, betan = 0, betas = 0;
};

}  // namespace sudodem

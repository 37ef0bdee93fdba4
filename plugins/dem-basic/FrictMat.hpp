// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <numbers>

#include "sudodem/Material.hpp"

namespace sudodem {

/// YADE's elastic-frictional material: contact stiffness from Young's modulus and radii.
class FrictMat final : public Material {
 public:
  static constexpr const char* kTypeName = "FrictMat";
  static constexpr const char* kTypeDoc =
      "Elastic-frictional material (YADE): stiffness from Young's modulus and the radii.";
  static void declare(Declaration<FrictMat>& d) {
    d.real("young", &FrictMat::young, 1e9,
           "Young's modulus; the contact stiffness is kn = 2 Ea Ra Eb Rb / (Ea Ra + Eb Rb)")
        .min(0)
        .units("Pa");
    d.real("poisson", &FrictMat::poisson, 0.25,
           "ratio ks/kn (YADE's 'poisson' is a stiffness ratio, not Poisson's ratio)")
        .min(0);
    d.real("frictionAngle", &FrictMat::frictionAngle, 0.5,
           "interparticle friction angle; a contact takes the smaller of the two")
        .range(0, std::numbers::pi / 2)
        .units("rad");
  }
  bool setFrictionAngle(Real radians) override {
    frictionAngle = radians;
    return true;
  }

  Real young = 1e9, poisson = 0.25, frictionAngle = 0.5;
};

}  // namespace sudodem

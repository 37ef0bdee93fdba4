// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <numbers>

#include "sudodem/Material.hpp"

namespace hertzmindlin {

using namespace sudodem;

/// An elastic-frictional material described by true elastic constants (Young's modulus and
/// Poisson's ratio), for the Hertz-Mindlin contact law.
class HertzMindlinMat final : public Material {
 public:
  static constexpr const char* kTypeName = "HertzMindlinMat";
  static constexpr const char* kTypeDoc =
      "Elastic-frictional material with true elastic constants (Young's modulus, Poisson's ratio) for "
      "Hertz-Mindlin contacts.";
  static void declare(Declaration<HertzMindlinMat>& d) {
    d.setDefault("density", 2650.0);
    d.real("young", &HertzMindlinMat::young, 7e10, "Young's modulus of the solid (not a contact stiffness)")
        .min(0, true)
        .units("Pa");
    d.real("poisson", &HertzMindlinMat::poisson, 0.25, "Poisson's ratio of the solid (not YADE's stiffness ratio)")
        .range(0, 0.5);
    d.real("frictionAngle", &HertzMindlinMat::frictionAngle, 0.5,
           "interparticle friction angle; a contact takes the smaller of the two")
        .range(0, std::numbers::pi / 2)
        .units("rad");
  }
  bool setFrictionAngle(Real radians) override {
    frictionAngle = radians;
    return true;
  }

  Real young = 7e10, poisson = 0.25, frictionAngle = 0.5;
};

}  // namespace hertzmindlin

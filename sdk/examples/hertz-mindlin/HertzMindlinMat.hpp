// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Material.hpp"

namespace hertzmindlin {

/// An elastic-frictional material described by true elastic constants (Young's modulus and
/// Poisson's ratio), for the Hertz-Mindlin contact law.
class HertzMindlinMat : public sudodem::Material {
 public:
  explicit HertzMindlinMat(const sudodem::Params& p);
  static sudodem::Schema schema();
  bool setFrictionAngle(sudodem::Real radians) override {
    frictionAngle = radians;
    return true;
  }

  sudodem::Real young;          ///< Young's modulus [Pa]
  sudodem::Real poisson;        ///< Poisson's ratio
  sudodem::Real frictionAngle;  ///< interparticle friction angle [rad]
};

}  // namespace hertzmindlin

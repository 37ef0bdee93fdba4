// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Component.hpp"
#include "sudodem/Types.hpp"

namespace sudodem {

class Material : public Component {
 public:
  explicit Material(const Params& p) : Component(p), density(p.real("density")) {}

  /// Index of the material's type in the dispatch tables (set by the kernel).
  int materialType = -1;
  /// Index of this material in the scene (bodies refer to it).
  int index = -1;
  Real density;

  /// SetFriction: changes the friction angle [rad] of a material that has one (its
  /// `parameters` are updated by the kernel). False: the type has no friction angle.
  virtual bool setFrictionAngle(Real /*radians*/) { return false; }

  static Schema baseSchema(double defaultDensity = 1000.0) {
    Schema s = Component::baseSchema();
    s.real("density", defaultDensity, "mass density").min(0, true).units("kg/m^3");
    return s;
  }
};

}  // namespace sudodem

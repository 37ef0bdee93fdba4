// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Component.hpp"
#include "sudodem/Declaration.hpp"
#include "sudodem/Types.hpp"

namespace sudodem {

class Material : public Component {
 public:
  /// Index of the material's type in the dispatch tables (set by the kernel).
  int materialType = -1;
  /// Index of this material in the scene (bodies refer to it).
  int index = -1;
  Real density = 1000;

  /// SetFriction: changes the friction angle [rad] of a material that has one (its
  /// `parameters` are updated by the kernel). False: the type has no friction angle.
  virtual bool setFrictionAngle(Real /*radians*/) { return false; }

  /// The parameters every material has (a type may change the default with setDefault).
  template <class T>
  static void declareBase(Declaration<T>& d) {
    d.real("density", &Material::density, 1000.0, "mass density").min(0, true).units("kg/m^3");
  }
};

}  // namespace sudodem

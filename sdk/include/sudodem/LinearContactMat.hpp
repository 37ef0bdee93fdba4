// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <numbers>

#include "sudodem/Declaration.hpp"
#include "sudodem/Material.hpp"

namespace sudodem {

/// The material of SudoDEM's linear spring-dashpot-Coulomb law, shared by its non-spherical
/// families (SuperquadricsMat, GJKParticleMat, ...: the same fields, defaults and Ip2 rule,
/// sudodem/LinearContactRule.hpp): explicit contact stiffnesses, friction angle, viscous
/// damping ratios. Not a component itself: a plugin's material derives from it
/// (`using Super = LinearContactMat;`), declares the fields with declareLinear(), and an Ip2
/// functor typed on LinearContactMat then serves every pair of such materials, also of
/// different plugins (the dispatcher prefers a functor typed on the exact material).
class LinearContactMat : public Material {
 public:
  static constexpr const char* kTypeName = "LinearContactMat";

  Real Kn = 1e8, Ks = 1e5, frictionAngle = 0.5, betan = 0, betas = 0;

  bool setFrictionAngle(Real radians) override {
    frictionAngle = radians;
    return true;
  }

  /// The five parameters, for `static void declare(Declaration<Derived>& d)` of a derived
  /// material (the members are the base's; Declaration binds them through the derived type).
  template <class T>
  static void declareLinear(Declaration<T>& d) {
    d.real("Kn", &LinearContactMat::Kn, 1e8,
           "normal contact stiffness; a particle pair takes the harmonic mean 2 Kn1 Kn2/(Kn1 + Kn2)")
        .min(0, true)
        .units("N/m");
    d.real("Ks", &LinearContactMat::Ks, 1e5, "tangential contact stiffness; a particle pair takes the harmonic mean")
        .min(0)
        .units("N/m");
    d.real("frictionAngle", &LinearContactMat::frictionAngle, 0.5,
           "friction angle; a particle pair takes the smaller one")
        .range(0, std::numbers::pi / 2)
        .units("rad");
    d.real("betan", &LinearContactMat::betan, 0,
           "normal viscous damping as a fraction of critical; a pair takes the larger one")
        .range(0, 1);
    d.real("betas", &LinearContactMat::betas, 0,
           "tangential viscous damping as a fraction of critical; a pair takes the larger one")
        .range(0, 1);
  }
};

}  // namespace sudodem

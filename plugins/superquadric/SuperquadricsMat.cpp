// SPDX-License-Identifier: GPL-3.0-or-later
#include "SuperquadricsMat.hpp"

namespace sudodem {

SuperquadricsMat::SuperquadricsMat(const Params& p)
    : Material(p),
      Kn(p.real("Kn")),
      Ks(p.real("Ks")),
      frictionAngle(p.real("frictionAngle")),
      betan(p.real("betan")),
      betas(p.real("betas")) {}

Schema SuperquadricsMat::schema() {
  Schema s = Material::baseSchema(1000.0);
  s.real("Kn", 1e8, "normal contact stiffness; a particle pair takes the harmonic mean 2 Kn1 Kn2/(Kn1 + Kn2)")
      .min(0, true)
      .units("N/m");
  s.real("Ks", 1e5, "tangential contact stiffness; a particle pair takes the harmonic mean").min(0).units("N/m");
  s.real("frictionAngle", 0.5, "friction angle; a particle pair takes the smaller one")
      .range(0, 1.5707963267948966)
      .units("rad");
  s.real("betan", 0, "normal viscous damping as a fraction of critical; a pair takes the larger one").range(0, 1);
  s.real("betas", 0, "tangential viscous damping as a fraction of critical; a pair takes the larger one").range(0, 1);
  return s;
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "FrictMat.hpp"

namespace sudodem {

FrictMat::FrictMat(const Params& p)
    : Material(p), young(p.real("young")), poisson(p.real("poisson")), frictionAngle(p.real("frictionAngle")) {}

Schema FrictMat::schema() {
  Schema s = Material::baseSchema(1000.0);
  s.real("young", 1e9, "Young's modulus; the contact stiffness is kn = 2 Ea Ra Eb Rb / (Ea Ra + Eb Rb)")
      .min(0)
      .units("Pa");
  s.real("poisson", 0.25, "ratio ks/kn (YADE's 'poisson' is a stiffness ratio, not Poisson's ratio)").min(0);
  s.real("frictionAngle", 0.5, "interparticle friction angle; a contact takes the smaller of the two")
      .range(0, 1.5707963267948966)
      .units("rad");
  return s;
}

}  // namespace sudodem

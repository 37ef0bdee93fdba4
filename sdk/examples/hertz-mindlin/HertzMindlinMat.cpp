// SPDX-License-Identifier: GPL-3.0-or-later
#include "HertzMindlinMat.hpp"

namespace hertzmindlin {

using namespace sudodem;

HertzMindlinMat::HertzMindlinMat(const Params& p)
    : Material(p), young(p.real("young")), poisson(p.real("poisson")), frictionAngle(p.real("frictionAngle")) {}

Schema HertzMindlinMat::schema() {
  Schema s = Material::baseSchema(2650.0);
  s.real("young", 7e10, "Young's modulus of the solid (not a contact stiffness)").min(0, true).units("Pa");
  s.real("poisson", 0.25, "Poisson's ratio of the solid (not YADE's stiffness ratio)").range(0, 0.5);
  s.real("frictionAngle", 0.5, "interparticle friction angle; a contact takes the smaller of the two")
      .range(0, 1.5707963267948966)
      .units("rad");
  return s;
}

}  // namespace hertzmindlin

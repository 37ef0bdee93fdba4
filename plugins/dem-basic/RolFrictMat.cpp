// SPDX-License-Identifier: GPL-3.0-or-later
#include "RolFrictMat.hpp"

namespace sudodem {

RolFrictMat::RolFrictMat(const Params& p)
    : Material(p),
      Kn(p.real("Kn")),
      Ks(p.real("Ks")),
      frictionAngle(p.real("frictionAngle")),
      alphaKr(p.real("alphaKr")),
      alphaKtw(p.real("alphaKtw")),
      etaRoll(p.real("etaRoll")),
      etaTwist(p.real("etaTwist")) {}

Schema RolFrictMat::schema() {
  Schema s = Material::baseSchema(1000.0);
  s.real("Kn", 1e7, "normal contact stiffness; a contact takes the harmonic mean 2 Kn1 Kn2 / (Kn1 + Kn2)")
      .min(0)
      .units("N/m");
  s.real("Ks", 1e7, "tangential contact stiffness (harmonic mean, as Kn)").min(0).units("N/m");
  s.real("frictionAngle", 0.5, "interparticle friction angle; a contact takes the smaller of the two")
      .range(0, 1.5707963267948966)
      .units("rad");
  s.real("alphaKr", 2.0, "rolling stiffness coefficient: kr = 0.25 Ra Rb kn alphaKr^2").min(0);
  s.real("alphaKtw", 2.0, "twisting stiffness coefficient: ktw = 0.5 Ra Rb ks alphaKtw^2").min(0);
  s.real("etaRoll", -1.0, "rolling plastic limit coefficient; negative: elastic rolling without a cap");
  s.real("etaTwist", -1.0, "twisting coefficient (accepted for SudoDEM compatibility; the twist cap uses alphaKr)");
  return s;
}

}  // namespace sudodem

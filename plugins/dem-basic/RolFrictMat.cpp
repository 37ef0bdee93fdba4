// SPDX-License-Identifier: GPL-3.0-or-later
#include "RolFrictMat.hpp"

namespace sudodem {

void RolFrictMat::declare(Declaration<RolFrictMat>& d) {
  d.real("Kn", &RolFrictMat::Kn, 1e7,
         "normal contact stiffness; a contact takes the harmonic mean 2 Kn1 Kn2 / (Kn1 + Kn2)")
      .min(0)
      .units("N/m");
  d.real("Ks", &RolFrictMat::Ks, 1e7, "tangential contact stiffness (harmonic mean, as Kn)").min(0).units("N/m");
  d.real("frictionAngle", &RolFrictMat::frictionAngle, 0.5,
         "interparticle friction angle; a contact takes the smaller of the two")
      .range(0, std::numbers::pi / 2)
      .units("rad");
  d.real("alphaKr", &RolFrictMat::alphaKr, 2.0, "rolling stiffness coefficient: kr = 0.25 Ra Rb kn alphaKr^2").min(0);
  d.real("alphaKtw", &RolFrictMat::alphaKtw, 2.0, "twisting stiffness coefficient: ktw = 0.5 Ra Rb ks alphaKtw^2")
      .min(0);
  d.real("etaRoll", &RolFrictMat::etaRoll, -1.0,
         "rolling plastic limit coefficient; negative: elastic rolling without a cap");
  d.ignored("etaTwist", ParamType::Float, -1.0,
            "twisting coefficient of SudoDEM; accepted and ignored: the twist cap uses alphaKr, as in SudoDEM");
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "PolySuperellipsoidLaw.hpp"

#include "sudodem/LinearLaw.hpp"

namespace sudodem {

void PolySuperellipsoidLaw::declare(Declaration<PolySuperellipsoidLaw>& d) {
  d.ignored("traceEnergy", ParamType::Bool, false,
            "accepted for SudoDEM compatibility; no energy is traced (as in SudoDEM)");
}

bool PolySuperellipsoidLaw::go(const Scene& scene, ScGeom& g, PolySuperellipsoidPhys& p, Contact& c) const {
  if (!(g.penetrationDepth > 0)) return false;
  linearSpringDashpotCoulomb(scene, c, g, p, p.betan, p.betas);
  return true;
}

}  // namespace sudodem

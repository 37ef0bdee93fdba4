// SPDX-License-Identifier: GPL-3.0-or-later
#include "SuperquadricsLaw.hpp"

#include "sudodem/LinearLaw.hpp"

namespace sudodem {

void SuperquadricsLaw::declare(Declaration<SuperquadricsLaw>& d) {
  d.ignored("traceEnergy", ParamType::Bool, false,
            "accepted for SudoDEM compatibility; no energy is traced (as in SudoDEM)");
}

bool SuperquadricsLaw::go(const Scene& scene, SuperquadricsGeom& g, SuperquadricsPhys& p, Contact& c) const {
  if (!(g.penetrationDepth > 0)) return false;
  linearSpringDashpotCoulomb(scene, c, g, p, p.betan, p.betas);
  return true;
}

}  // namespace sudodem

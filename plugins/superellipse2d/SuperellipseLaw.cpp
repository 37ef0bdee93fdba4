// SPDX-License-Identifier: GPL-3.0-or-later
#include "SuperellipseLaw.hpp"

#include "sudodem/LinearLaw.hpp"

namespace sudodem {

void SuperellipseLaw::declare(Declaration<SuperellipseLaw>& d) {
  d.ignored("traceEnergy", ParamType::Bool, false,
            "accepted for SudoDEM compatibility; no energy is traced (as in SudoDEM)");
}

bool SuperellipseLaw::go(const Scene& scene, ScGeom& g, SuperellipsePhys& p, Contact& c) const {
  if (!(g.penetrationDepth > 0)) return false;
  linearSpringDashpotCoulomb(scene, c, g, p, p.betan, p.betas);
  return true;
}

}  // namespace sudodem

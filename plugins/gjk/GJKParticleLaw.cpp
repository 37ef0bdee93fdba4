// SPDX-License-Identifier: GPL-3.0-or-later
#include "GJKParticleLaw.hpp"

#include "sudodem/LinearLaw.hpp"

namespace sudodem {

void GJKParticleLaw::declare(Declaration<GJKParticleLaw>& d) {
  d.ignored("traceEnergy", ParamType::Bool, false,
            "accepted for SudoDEM compatibility; no energy is traced (as in SudoDEM)");
}

bool GJKParticleLaw::go(const Scene& scene, ScGeom& g, GJKParticlePhys& p, Contact& c) const {
  if (!(g.penetrationDepth > 0)) return false;
  linearSpringDashpotCoulomb(scene, c, g, p, p.betan, p.betas);
  return true;
}

}  // namespace sudodem

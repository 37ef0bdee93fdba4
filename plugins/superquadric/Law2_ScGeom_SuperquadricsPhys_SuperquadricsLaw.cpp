// SPDX-License-Identifier: GPL-3.0-or-later
#include "Law2_ScGeom_SuperquadricsPhys_SuperquadricsLaw.hpp"

#include "sudodem/LinearLaw.hpp"

namespace sudodem {

bool Law2_ScGeom_SuperquadricsPhys_SuperquadricsLaw::go(const Scene& scene, ScGeom& sc, SuperquadricsPhys& p,
                                                        Contact& c) const {
  if (!(sc.penetrationDepth > 0)) return false;
  // The physics is made on the first touching step, so a fresh one starts the shear force.
  const bool isNew = c.isFresh(scene.iter);
  ScGeom g;
  g.contactPoint = sc.contactPoint;
  g.penetrationDepth = sc.penetrationDepth;
  g.normal = isNew ? sc.normal : p.previousNormal;
  g.precompute(scene, c.id1, c.id2, sc.normal, isNew);
  p.previousNormal = sc.normal;
  linearSpringDashpotCoulomb(scene, c, g, p, p.betan, p.betas);
  return true;
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "Law2_ScGeom_SuperquadricsPhys_SuperquadricsLaw.hpp"

#include "SuperquadricsGeom.hpp"
#include "SuperquadricsLaw.hpp"
#include "SuperquadricsPhys.hpp"

namespace sudodem {

bool Law2_ScGeom_SuperquadricsPhys_SuperquadricsLaw::go(const Scene& scene, Contact& c) const {
  const IGeom& sc = *c.geom;
  auto& p = static_cast<SuperquadricsPhys&>(*c.phys);
  if (!(sc.penetrationDepth > 0)) return false;
  // The physics is made on the first touching step, so a fresh one starts the shear force.
  const bool isNew = c.isFresh(scene.iter);
  SuperquadricsGeom g;
  g.contactPoint = sc.contactPoint;
  g.penetrationDepth = sc.penetrationDepth;
  g.normal = isNew ? sc.normal : p.previousNormal;
  g.precompute(scene, c.id1, c.id2, sc.normal, isNew);
  p.previousNormal = sc.normal;
  SuperquadricsLaw::applyForces(scene, c, g, p);
  return true;
}

}  // namespace sudodem

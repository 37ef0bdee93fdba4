// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Wall_Sphere_HertzGeom.hpp"

#include <memory>

#include "HertzGeom.hpp"
#include "sudodem/PlaneShape.hpp"

namespace hertzmindlin {

using namespace sudodem;

bool Ig2_Wall_Sphere_HertzGeom::go(const Scene& scene, Contact& c) const {
  const BodyStore& b = scene.bodies;
  const auto iw = static_cast<std::size_t>(c.id1), is = static_cast<std::size_t>(c.id2);
  // Registered for the shape "Wall", which exposes its plane as the SDK's PlaneShape.
  const auto& wall = static_cast<const PlaneShape&>(*b.shape[iw]);
  const Real r = b.shape[is]->boundingRadius();
  const int ax = wall.axis;
  const Real offset = b.pos[is][ax] - b.pos[iw][ax];
  const bool isNew = !c.geom;
  Real side;
  if (wall.sense != 0) {
    side = static_cast<Real>(wall.sense);
  } else if (isNew) {
    side = offset > 0 ? 1.0 : -1.0;
  } else {
    // A running contact keeps its side: a sphere pushed through a two-sided wall is
    // pushed back rather than across.
    side = c.geom->normal[ax];
  }
  const Real dist = side * offset;  // of the centre in front of the active side
  // A contact starts only in front of the active side; it ends when the overlap does.
  if (dist >= r || (isNew && dist <= 0)) return false;
  if (isNew) c.geom = std::make_unique<HertzGeom>();
  auto& g = static_cast<HertzGeom&>(*c.geom);
  Vector3r n = Vector3r::Zero();
  n[ax] = side;
  g.penetrationDepth = r - dist;
  g.contactPoint = b.pos[is];
  g.contactPoint[ax] = b.pos[iw][ax];
  g.effectiveRadius = r;
  g.update(scene, c.id1, c.id2, n, isNew);
  return true;
}

}  // namespace hertzmindlin

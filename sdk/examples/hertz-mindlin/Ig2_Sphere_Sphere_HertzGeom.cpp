// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Sphere_Sphere_HertzGeom.hpp"

#include <cmath>
#include <memory>

#include "HertzGeom.hpp"

namespace hertzmindlin {

using namespace sudodem;

bool Ig2_Sphere_Sphere_HertzGeom::go(const Scene& scene, Contact& c) const {
  const BodyStore& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Real r1 = b.shape[i1]->boundingRadius();
  const Real r2 = b.shape[i2]->boundingRadius();
  const Vector3r d = b.pos[i2] - b.pos[i1];
  const Real dist = d.norm();
  // Hertz has no force at a distance: the contact exists while the spheres overlap.
  if (dist >= r1 + r2 || dist <= 0) return false;
  const bool isNew = !c.geom;
  if (isNew) c.geom = std::make_unique<HertzGeom>();
  auto& g = static_cast<HertzGeom&>(*c.geom);
  const Vector3r n = d / dist;
  g.penetrationDepth = r1 + r2 - dist;
  // The middle of the overlap, on the line of centres.
  g.contactPoint = b.pos[i1] + (r1 - 0.5 * g.penetrationDepth) * n;
  g.effectiveRadius = r1 * r2 / (r1 + r2);
  g.update(scene, c.id1, c.id2, n, isNew);
  return true;
}

}  // namespace hertzmindlin

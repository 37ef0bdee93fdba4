// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_GJKParticle_GJKParticle_GJKParticleGeom.hpp"

#include <typeinfo>

#include "CounterAttributes.hpp"
#include "GJKSearch.hpp"
#include "GJKSphere.hpp"

namespace sudodem {

void Ig2_GJKParticle_GJKParticle_GJKParticleGeom::declare(Declaration<Ig2_GJKParticle_GJKParticle_GJKParticleGeom>& d) {
  declareCounterAttributes(d);
}

bool Ig2_GJKParticle_GJKParticle_GJKParticleGeom::go(const Scene& scene, const GJKParticle& s1, const GJKParticle& s2,
                                                     Contact& c, GJKParticleGeom* geom) const {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Vector3r d = b.pos[i2] - b.pos[i1];
  const Real reach1 = s1.boundingRadius(), reach2 = s2.boundingRadius();
  if (d.squaredNorm() > (reach1 + reach2) * (reach1 + reach2)) return false;
  const bool isNew = geom == nullptr;
  // GJKSphere is final: the type test is a comparison of type_info, cheaper than a cast.
  if (typeid(s1) == typeid(GJKSphere) && typeid(s2) == typeid(GJKSphere)) {
    // The rounded spheres have radius + margin (within reach1 + reach2 of each other here).
    const Real dist = d.norm();
    const Real depth = reach1 + reach2 - dist;
    if (!(depth > 0)) return false;
    const Vector3r n = dist > 0 ? Vector3r(d / dist) : Vector3r::UnitX();
    GJKParticleGeom& g = isNew ? create(c) : *geom;
    g.warm.direction = n;
    g.update(scene, c.id1, c.id2, n, b.pos[i1] + reach1 * n, b.pos[i2] - reach2 * n, depth, 0, isNew, false);
    return true;
  }
  const convex::PlacedShape A{&s1, b.pos[i1], b.ori[i1].toRotationMatrix(), s1.margin, reach1};
  const convex::PlacedShape B{&s2, b.pos[i2], b.ori[i2].toRotationMatrix(), s2.margin, reach2};
  convex::Result r;
  convex::WarmStart warm;
  if (!gjk_search::touch(c, geom, A, B, counters, r, warm)) return false;
  GJKParticleGeom& g = isNew ? create(c) : *geom;
  g.warm = warm;
  // GJK's closest points, also for faces lying on faces (one point of the patch). Spreading
  // the point over the touching vertices, as the wall functor does, was tried: with one
  // spring of the deepest vertex's depth at a moving point the force is not conservative,
  // and two stacked cubes rocked with 100 times the kinetic energy (docs/shapes/gjk.md).
  g.update(scene, c.id1, c.id2, r.normal, r.point1, r.point2, r.depth, r.iterations, isNew, false);
  return true;
}

}  // namespace sudodem

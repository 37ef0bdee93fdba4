// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_GJKParticle_ConvexShape_GJKParticleGeom.hpp"

#include "CounterAttributes.hpp"
#include "GJKSearch.hpp"
#include "sudodem/SphereShape.hpp"

namespace sudodem {

void Ig2_GJKParticle_ConvexShape_GJKParticleGeom::declare(Declaration<Ig2_GJKParticle_ConvexShape_GJKParticleGeom>& d) {
  declareCounterAttributes(d);
}

bool Ig2_GJKParticle_ConvexShape_GJKParticleGeom::go(const Scene& scene, const GJKParticle& s1, const ConvexShape& s2,
                                                     Contact& c, GJKParticleGeom* geom) const {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Vector3r d = b.pos[i2] - b.pos[i1];
  const Real reach1 = s1.boundingRadius(), reach2 = s2.boundingRadius();
  if (d.squaredNorm() > (reach1 + reach2) * (reach1 + reach2)) return false;
  // Body 2 as a rounded core: a sphere is a point with its radius as margin (GJK then
  // measures the distance to its centre, exactly), a GJK particle its core and margin.
  const ConvexShape* core2 = &s2;
  Real margin2 = 0;
  if (const auto* ball = dynamic_cast<const SphereShape*>(&s2)) {
    core2 = &point_;
    margin2 = ball->radius;
  } else if (const auto* rounded = dynamic_cast<const GJKParticle*>(&s2)) {
    margin2 = rounded->margin;
  }
  const convex::PlacedShape A{&s1, b.pos[i1], b.ori[i1].toRotationMatrix(), s1.margin, reach1};
  const convex::PlacedShape B{core2, b.pos[i2], b.ori[i2].toRotationMatrix(), margin2, reach2};
  convex::Result r;
  convex::WarmStart warm;
  if (!gjk_search::touch(c, geom, A, B, counters, r, warm)) return false;
  const bool isNew = geom == nullptr;
  GJKParticleGeom& g = isNew ? create(c) : *geom;
  g.warm = warm;
  g.update(scene, c.id1, c.id2, r.normal, r.point1, r.point2, r.depth, r.iterations, isNew, false);
  return true;
}

}  // namespace sudodem

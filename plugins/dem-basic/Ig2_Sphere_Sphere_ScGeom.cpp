// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Sphere_Sphere_ScGeom.hpp"

#include <memory>

#include "ScGeom.hpp"
#include "Sphere.hpp"

namespace sudodem {

Ig2_Sphere_Sphere_ScGeom::Ig2_Sphere_Sphere_ScGeom(const Params& p)
    : GeomFunctor(p),
      interactionDetectionFactor(p.real("interactionDetectionFactor")),
      avoidGranularRatcheting(p.boolean("avoidGranularRatcheting")) {}

Schema Ig2_Sphere_Sphere_ScGeom::schema() {
  Schema s = Component::baseSchema();
  s.real("interactionDetectionFactor", 1.0, "a contact starts when the distance is below this factor times r1 + r2")
      .min(0, true);
  s.boolean("avoidGranularRatcheting", true,
            "compute the relative velocity with undeformed radii (YADE/SudoDEM default), avoiding ratcheting");
  return s;
}

bool Ig2_Sphere_Sphere_ScGeom::go(const Scene& scene, Contact& c) const {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Real r1 = static_cast<const Sphere&>(*b.shape[i1]).radius;
  const Real r2 = static_cast<const Sphere&>(*b.shape[i2]).radius;
  const Vector3r d = b.pos[i2] - b.pos[i1];
  const Real dist2 = d.squaredNorm();
  const bool isNew = !c.geom;
  if (isNew) {
    const Real reach = interactionDetectionFactor * (r1 + r2);
    if (dist2 > reach * reach) return false;
    c.geom = std::make_unique<ScGeom>();
  }
  auto& g = static_cast<ScGeom&>(*c.geom);
  const Real dist = std::sqrt(dist2);
  const Vector3r n = d / dist;
  g.penetrationDepth = r1 + r2 - dist;
  g.contactPoint = b.pos[i1] + (r1 - 0.5 * g.penetrationDepth) * n;
  g.radius1 = r1;
  g.radius2 = r2;
  g.precompute(scene, c.id1, c.id2, n, isNew, avoidGranularRatcheting);
  return true;
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Sphere_Sphere_ScGeom.hpp"

#include <cassert>
#include <cmath>

#include "Law2_ScGeom_FrictPhys_CundallStrack.hpp"

namespace sudodem {

void Ig2_Sphere_Sphere_ScGeom::declare(Declaration<Ig2_Sphere_Sphere_ScGeom>& d) {
  d.real("interactionDetectionFactor", &Ig2_Sphere_Sphere_ScGeom::interactionDetectionFactor, 1.0,
         "a contact starts when the distance is below this factor times r1 + r2")
      .min(0, true);
  d.boolean("avoidGranularRatcheting", &Ig2_Sphere_Sphere_ScGeom::avoidGranularRatcheting, true,
            "compute the relative velocity with undeformed radii (YADE/SudoDEM default), avoiding ratcheting");
}

[[gnu::always_inline]] inline ScGeom* Ig2_Sphere_Sphere_ScGeom::geometry(const Scene& scene, Real r1, Real r2,
                                                                         Contact& c, ScGeom* geom) const {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Vector3r d = b.pos[i2] - b.pos[i1];
  const Real dist2 = d.squaredNorm();
  const bool isNew = geom == nullptr;
  if (isNew) {
    const Real reach = interactionDetectionFactor * (r1 + r2);
    if (dist2 > reach * reach) return nullptr;
    geom = &create(c);
  }
  ScGeom& g = *geom;
  const Real dist = std::sqrt(dist2);
  const Vector3r n = d / dist;
  g.penetrationDepth = r1 + r2 - dist;
  g.contactPoint = b.pos[i1] + (r1 - 0.5 * g.penetrationDepth) * n;
  g.radius1 = r1;
  g.radius2 = r2;
  updateSphereContactFrame(scene, c, g, n, isNew, avoidGranularRatcheting);
  return geom;
}

bool Ig2_Sphere_Sphere_ScGeom::go(const Scene& scene, const SphereShape& s1, const SphereShape& s2, Contact& c,
                                  ScGeom* geom) const {
  return geometry(scene, s1.radius, s2.radius, c, geom) != nullptr;
}

FusedOutcome Ig2_Sphere_Sphere_ScGeom::cundallStrackStep(const Scene& scene, Contact& c, const GeomFunctor& ig2,
                                                         const LawFunctor& law) {
  // The kernel calls this only for the pair fuse() accepted: the types are known.
  const auto& self = static_cast<const Ig2_Sphere_Sphere_ScGeom&>(ig2);
  const auto& radius = scene.bodies.radius;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  assert(radius[i1] == detail::checkedDowncast<const SphereShape>(*scene.bodies.shape[i1]).radius);
  assert(radius[i2] == detail::checkedDowncast<const SphereShape>(*scene.bodies.shape[i2]).radius);
  ScGeom* g = self.geometry(scene, radius[i1], radius[i2], c, static_cast<ScGeom*>(c.geom.get()));
  if (g == nullptr) return FusedOutcome::Apart;
  if (!c.phys) return FusedOutcome::NeedsPhysics;
  const auto& l = static_cast<const Law2_ScGeom_FrictPhys_CundallStrack&>(law);
  return l.step(scene, *g, static_cast<FrictPhys&>(*c.phys), c) ? FusedOutcome::Kept : FusedOutcome::Ended;
}

FusedContactStep Ig2_Sphere_Sphere_ScGeom::fuse(const LawFunctor& law) const {
  // The law's exact type (it is final): a law derived from it would compute something else.
  if (dynamic_cast<const Law2_ScGeom_FrictPhys_CundallStrack*>(&law) == nullptr) return nullptr;
  return &cundallStrackStep;
}

}  // namespace sudodem

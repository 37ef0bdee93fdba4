// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Wall_Sphere_ScGeom.hpp"

#include <cassert>

#include "Ig2_Sphere_Sphere_ScGeom.hpp"
#include "Law2_ScGeom_FrictPhys_CundallStrack.hpp"

namespace sudodem {

void Ig2_Wall_Sphere_ScGeom::declare(Declaration<Ig2_Wall_Sphere_ScGeom>& d) {
  d.boolean("avoidGranularRatcheting", &Ig2_Wall_Sphere_ScGeom::avoidGranularRatcheting, true,
            "avoid granular ratcheting in the relative velocity (as Ig2_Sphere_Sphere_ScGeom; SudoDEM's noRatch)");
}

[[gnu::always_inline]] inline ScGeom* Ig2_Wall_Sphere_ScGeom::geometry(const Scene& scene, const PlaneShape& wall,
                                                                       Real r, Contact& c, ScGeom* geom) const {
  const auto& b = scene.bodies;
  const auto iw = static_cast<std::size_t>(c.id1), is = static_cast<std::size_t>(c.id2);
  const int ax = wall.axis;
  const Real s = b.pos[is][ax] - b.pos[iw][ax];
  const Real side = wall.side(s, geom);
  const Real dist = side * s;  // signed distance of the centre in front of the active side
  const bool isNew = geom == nullptr;
  if (isNew) {
    // A contact starts only on the active side: a sphere behind a one-sided wall does not
    // interact with it. Once in contact, a sphere pushed past the plane is pushed back.
    if (dist > r || dist <= 0) return nullptr;
    geom = &create(c);
  }
  ScGeom& g = *geom;
  Vector3r n = Vector3r::Zero();
  n[ax] = side;
  g.penetrationDepth = r - dist;
  g.contactPoint = b.pos[is];
  g.contactPoint[ax] = b.pos[iw][ax];
  g.radius1 = r;
  g.radius2 = r;
  updateSphereContactFrame(scene, c, g, n, isNew, avoidGranularRatcheting);
  return geom;
}

bool Ig2_Wall_Sphere_ScGeom::go(const Scene& scene, const PlaneShape& wall, const SphereShape& sphere, Contact& c,
                                ScGeom* geom) const {
  return geometry(scene, wall, sphere.radius, c, geom) != nullptr;
}

FusedOutcome Ig2_Wall_Sphere_ScGeom::cundallStrackStep(const Scene& scene, Contact& c, const GeomFunctor& ig2,
                                                       const LawFunctor& law) {
  // The kernel calls this only for the pair fuse() accepted: the types are known.
  const auto& self = static_cast<const Ig2_Wall_Sphere_ScGeom&>(ig2);
  const auto& b = scene.bodies;
  const auto iw = static_cast<std::size_t>(c.id1), is = static_cast<std::size_t>(c.id2);
  const auto& wall = detail::checkedDowncast<const PlaneShape>(*b.shape[iw]);
  assert(b.radius[is] == detail::checkedDowncast<const SphereShape>(*b.shape[is]).radius);
  ScGeom* g = self.geometry(scene, wall, b.radius[is], c, static_cast<ScGeom*>(c.geom.get()));
  if (g == nullptr) return FusedOutcome::Apart;
  if (!c.phys) return FusedOutcome::NeedsPhysics;
  const auto& l = static_cast<const Law2_ScGeom_FrictPhys_CundallStrack&>(law);
  return l.step(scene, *g, static_cast<FrictPhys&>(*c.phys), c) ? FusedOutcome::Kept : FusedOutcome::Ended;
}

FusedContactStep Ig2_Wall_Sphere_ScGeom::fuse(const LawFunctor& law) const {
  if (dynamic_cast<const Law2_ScGeom_FrictPhys_CundallStrack*>(&law) == nullptr) return nullptr;
  return &cundallStrackStep;
}

}  // namespace sudodem

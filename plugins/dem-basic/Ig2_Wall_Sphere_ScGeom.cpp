// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Wall_Sphere_ScGeom.hpp"

#include <memory>

#include "ScGeom.hpp"
#include "Sphere.hpp"
#include "Wall.hpp"

namespace sudodem {

Ig2_Wall_Sphere_ScGeom::Ig2_Wall_Sphere_ScGeom(const Params& p) : GeomFunctor(p), noRatch(p.boolean("noRatch")) {}

Schema Ig2_Wall_Sphere_ScGeom::schema() {
  Schema s = Component::baseSchema();
  s.boolean("noRatch", true, "avoid granular ratcheting in the relative velocity (as Ig2_Sphere_Sphere_ScGeom)");
  return s;
}

bool Ig2_Wall_Sphere_ScGeom::go(const Scene& scene, Contact& c) const {
  const auto& b = scene.bodies;
  const auto iw = static_cast<std::size_t>(c.id1), is = static_cast<std::size_t>(c.id2);
  const auto& wall = static_cast<const Wall&>(*b.shape[iw]);
  const Real r = static_cast<const Sphere&>(*b.shape[is]).radius;
  const int ax = wall.axis;
  const Real s = b.pos[is][ax] - b.pos[iw][ax];
  // Which way the wall pushes: a one-sided wall always towards its active side; a
  // two-sided wall towards the side the sphere's centre is on.
  const Real side = wall.sense != 0 ? static_cast<Real>(wall.sense) : (s > 0 ? 1.0 : -1.0);
  const Real dist = side * s;  // signed distance of the centre in front of the active side
  const bool isNew = !c.geom;
  if (isNew) {
    // A contact starts only on the active side: a sphere behind a one-sided wall does not
    // interact with it. Once in contact, a sphere pushed past the plane is pushed back.
    if (dist > r || dist <= 0) return false;
    c.geom = std::make_unique<ScGeom>();
  }
  auto& g = static_cast<ScGeom&>(*c.geom);
  Vector3r n = Vector3r::Zero();
  n[ax] = side;
  g.penetrationDepth = r - dist;
  g.contactPoint = b.pos[is];
  g.contactPoint[ax] = b.pos[iw][ax];
  g.radius1 = r;
  g.radius2 = r;
  g.precompute(scene, c.id1, c.id2, n, isNew, noRatch);
  return true;
}

}  // namespace sudodem

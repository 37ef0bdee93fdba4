// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Wall_Sphere_ScGeom.hpp"

#include "Ig2_Sphere_Sphere_ScGeom.hpp"

namespace sudodem {

void Ig2_Wall_Sphere_ScGeom::declare(Declaration<Ig2_Wall_Sphere_ScGeom>& d) {
  d.boolean("avoidGranularRatcheting", &Ig2_Wall_Sphere_ScGeom::avoidGranularRatcheting, true,
            "avoid granular ratcheting in the relative velocity (as Ig2_Sphere_Sphere_ScGeom; SudoDEM's noRatch)");
}

bool Ig2_Wall_Sphere_ScGeom::go(const Scene& scene, const PlaneShape& wall, const SphereShape& sphere, Contact& c,
                                ScGeom* geom) const {
  const auto& b = scene.bodies;
  const auto iw = static_cast<std::size_t>(c.id1), is = static_cast<std::size_t>(c.id2);
  const Real r = sphere.radius;
  const int ax = wall.axis;
  const Real s = b.pos[is][ax] - b.pos[iw][ax];
  const Real side = wall.side(s, geom);
  const Real dist = side * s;  // signed distance of the centre in front of the active side
  const bool isNew = geom == nullptr;
  if (isNew) {
    // A contact starts only on the active side: a sphere behind a one-sided wall does not
    // interact with it. Once in contact, a sphere pushed past the plane is pushed back.
    if (dist > r || dist <= 0) return false;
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
  return true;
}

}  // namespace sudodem

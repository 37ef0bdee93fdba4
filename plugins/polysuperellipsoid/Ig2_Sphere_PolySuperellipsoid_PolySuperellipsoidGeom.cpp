// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Sphere_PolySuperellipsoid_PolySuperellipsoidGeom.hpp"

#include "Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom.hpp"

namespace sudodem {

bool Ig2_Sphere_PolySuperellipsoid_PolySuperellipsoidGeom::go(const Scene& scene, const SphereShape& sphere,
                                                              const PolySuperellipsoid& s2, Contact& c,
                                                              PolySuperellipsoidGeom* geom) const {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Vector3r d = b.pos[i2] - b.pos[i1];
  const Real reach = sphere.radius + s2.boundingRadius();
  if (d.squaredNorm() > reach * reach) return false;
  // The sphere in the global frame (its orientation does not matter).
  ConvexBody A = ConvexBody::unturned(sphere, b.pos[i1]);
  A.smooth = true;
  const ConvexBody B = Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom::body(s2, b.pos[i2], b.ori[i2]);
  return Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom::touch(solver, scene, A, B, c, geom, false);
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Sphere_Superellipse_SuperellipseGeom.hpp"

namespace sudodem {

bool Ig2_Sphere_Superellipse_SuperellipseGeom::go(const Scene& scene, const SphereShape& disk, const Superellipse& s2,
                                                  Contact& c, SuperellipseGeom* geom) const {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Vector3r d = b.pos[i2] - b.pos[i1];
  const Real reach = disk.radius + s2.boundingRadius();
  if (d.squaredNorm() > reach * reach) return false;
  PlanarContact solver;
  solver.coldSamples = coldSamples;
  // The disk in the global frame (its orientation does not matter).
  return Ig2_Superellipse_Superellipse_SuperellipseGeom::touch(solver, scene, ConvexBody::unturned(disk, b.pos[i1]),
                                                               ConvexBody::placed(s2, b.pos[i2], b.ori[i2]), c, geom);
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Sphere_Superquadrics_SuperquadricsGeom.hpp"

#include "sudodem/SeparationHint.hpp"

namespace sudodem {

bool Ig2_Sphere_Superquadrics_SuperquadricsGeom::go(const Scene& scene, const SphereShape& sphere,
                                                    const Superquadrics& s2, Contact& c,
                                                    SuperquadricsGeom* geom) const {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Real r = sphere.radius;
  const Vector3r d = b.pos[i2] - b.pos[i1];
  const Real reach = r + s2.boundingRadius();
  if (d.squaredNorm() > reach * reach) return false;
  // The sphere through its support mapping, in the global frame (its orientation does not matter).
  const SuperquadricBody A = SuperquadricBody::unturned(sphere, b.pos[i1]);
  const SuperquadricBody B = SuperquadricBody::superquadric(s2, b.pos[i2], b.ori[i2]);
  const bool warm = geom != nullptr;
  if (!warm && separation_hint::provesSeparation(c, A, B)) return false;
  const CommonNormalResult res = solver.solve(A, B, warm ? predictedNormal(*geom) : d, warm);
  if (!res.touching) separation_hint::store(c, res.normal);
  if (!res.touching || !(res.depth > 0)) return false;
  const bool isNew = !warm;
  SuperquadricsGeom& g = isNew ? create(c) : *geom;
  g.setSurfacePoints(scene, c.id1, c.id2, res.normal, res.point1, res.point2, res.depth, isNew, false);
  g.solverIterations = res.iterations;
  return true;
}

}  // namespace sudodem

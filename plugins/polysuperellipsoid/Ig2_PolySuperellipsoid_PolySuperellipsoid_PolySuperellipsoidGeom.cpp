// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom.hpp"

#include <algorithm>

#include "sudodem/SeparationHint.hpp"

namespace sudodem {

ConvexBody Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom::body(const PolySuperellipsoid& s,
                                                                                  const Vector3r& x,
                                                                                  const Quaternionr& q) {
  ConvexBody b = ConvexBody::placed(s, x, q);
  b.blocky = std::max(s.eps1(), s.eps2()) < 0.5;
  b.smooth = std::min(s.eps1(), s.eps2()) >= 0.5;
  return b;
}

bool Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom::touch(const CommonNormalSolver& solver,
                                                                             const Scene& scene, const ConvexBody& A,
                                                                             const ConvexBody& B, Contact& c,
                                                                             PolySuperellipsoidGeom* geom,
                                                                             bool hintBoundTried) {
  const bool warm = geom != nullptr;
  if (!warm && separation_hint::provesSeparation(c, A, B, hintBoundTried)) return false;
  const Vector3r guess = warm ? predictedNormal(*geom) : Vector3r(B.pos - A.pos);
  const CommonNormalResult r = solver.solve(A, B, guess, warm);
  if (!r.touching) separation_hint::store(c, r.normal);
  if (!r.touching || !(r.depth > 0)) return false;
  const bool isNew = !warm;
  PolySuperellipsoidGeom& g = isNew ? create(c) : *geom;
  g.update(scene, c.id1, c.id2, r.normal, r.point1, r.point2, r.depth, r.iterations, isNew, false);
  return true;
}

bool Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom::go(const Scene& scene,
                                                                          const PolySuperellipsoid& s1,
                                                                          const PolySuperellipsoid& s2, Contact& c,
                                                                          PolySuperellipsoidGeom* geom) const {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Vector3r d = b.pos[i2] - b.pos[i1];
  const Real reach = s1.boundingRadius() + s2.boundingRadius();
  if (d.squaredNorm() > reach * reach) return false;
  // Most pairs the collider keeps do not touch: last step's separating direction is tried
  // before the rotation matrices are built.
  const bool warm = geom != nullptr;
  if (!warm && separation_hint::provesSeparationQuick(c, s1, b.pos[i1], b.ori[i1], s2, b.pos[i2], b.ori[i2]))
    return false;
  return touch(solver, scene, body(s1, b.pos[i1], b.ori[i1]), body(s2, b.pos[i2], b.ori[i2]), c, geom, true);
}

}  // namespace sudodem

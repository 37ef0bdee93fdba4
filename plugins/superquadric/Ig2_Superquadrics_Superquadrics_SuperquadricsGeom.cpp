// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Superquadrics_Superquadrics_SuperquadricsGeom.hpp"

#include "sudodem/SeparationHint.hpp"

namespace sudodem {

bool Ig2_Superquadrics_Superquadrics_SuperquadricsGeom::go(const Scene& scene, const Superquadrics& s1,
                                                           const Superquadrics& s2, Contact& c,
                                                           SuperquadricsGeom* geom) const {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Vector3r d = b.pos[i2] - b.pos[i1];
  const Real reach = s1.boundingRadius() + s2.boundingRadius();
  if (d.squaredNorm() > reach * reach) return false;
  Vector3r n;
  Real depth;
  Vector3r p1, p2;
  int iterations = 0;
  convex::EpaCache newTrack;
  if (s1.isSphere && s2.isSphere) {
    const Real dist = d.norm();
    depth = s1.rx + s2.rx - dist;
    if (!(depth > 0)) return false;
    n = dist > 0 ? Vector3r(d / dist) : Vector3r::UnitX();
    p1 = b.pos[i1] + s1.rx * n;
    p2 = b.pos[i2] - s2.rx * n;
  } else {
    const bool warm = geom != nullptr;
    if (!warm && separation_hint::provesSeparationQuick(c, s1, b.pos[i1], b.ori[i1], s2, b.pos[i2], b.ori[i2]))
      return false;
    const SuperquadricBody A = SuperquadricBody::superquadric(s1, b.pos[i1], b.ori[i1]);
    const SuperquadricBody B = SuperquadricBody::superquadric(s2, b.pos[i2], b.ori[i2]);
    if (!warm && separation_hint::provesSeparation(c, A, B, true)) return false;
    const Vector3r guess = warm ? predictedNormal(*geom) : d;
    // EPA's polytope of box-like pairs; a new contact's is stored when its geometry is made.
    convex::EpaCache& track = warm ? geom->track : newTrack;
    const CommonNormalResult r = solver.solve(A, B, guess, warm, &track);
    if (!r.touching) separation_hint::store(c, r.normal);
    if (!r.touching || !(r.depth > 0)) return false;
    n = r.normal;
    depth = r.depth;
    p1 = r.point1;
    p2 = r.point2;
    iterations = r.iterations;
  }
  const bool isNew = geom == nullptr;
  SuperquadricsGeom& g = isNew ? create(c) : *geom;
  g.setSurfacePoints(scene, c.id1, c.id2, n, p1, p2, depth, isNew, false);
  g.solverIterations = iterations;
  if (isNew) g.track = std::move(newTrack);
  return true;
}

}  // namespace sudodem

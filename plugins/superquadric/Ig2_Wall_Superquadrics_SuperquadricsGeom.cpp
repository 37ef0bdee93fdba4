// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Wall_Superquadrics_SuperquadricsGeom.hpp"

namespace sudodem {

bool Ig2_Wall_Superquadrics_SuperquadricsGeom::go(const Scene& scene, const PlaneShape& wall, const Superquadrics& s,
                                                  Contact& c, SuperquadricsGeom* geom) const {
  const auto& b = scene.bodies;
  const auto iw = static_cast<std::size_t>(c.id1), ip = static_cast<std::size_t>(c.id2);
  const int ax = wall.axis;
  const Real offset = b.pos[ip][ax] - b.pos[iw][ax];  // centre in front of the plane
  const Real side = wall.side(offset, geom);
  const bool isNew = geom == nullptr;
  if (side * offset > s.boundingRadius()) return false;  // cannot reach the plane
  Vector3r n = Vector3r::Zero();
  n[ax] = side;
  // Deepest point: the support point in -n.
  const Matrix3r R = b.ori[ip].toRotationMatrix();
  const Vector3r nl = -(R.transpose() * n);
  // The power-free upper bound of the support function first: most pairs of a wall and a
  // body within its bounding radius of it do not touch.
  if (!(s.supportBound(nl) > side * offset)) return false;
  Real h;
  const Vector3r pl = s.supportPoint(nl, h);
  const Vector3r p2 = b.pos[ip] + R * pl;
  const Real depth = side * (b.pos[iw][ax] - p2[ax]);  // = h - side * offset
  if (!(depth > 0)) return false;
  // A new contact needs part of the particle on the active side (not a particle that is
  // wholly behind a one-sided wall).
  if (isNew && side * offset < -s.boundingRadius()) return false;
  SuperquadricsGeom& g = isNew ? create(c) : *geom;
  Vector3r p1 = p2;
  p1[ax] = b.pos[iw][ax];
  g.setSurfacePoints(scene, c.id1, c.id2, n, p1, p2, depth, isNew, true);
  g.solverIterations = 0;
  return true;
}

}  // namespace sudodem

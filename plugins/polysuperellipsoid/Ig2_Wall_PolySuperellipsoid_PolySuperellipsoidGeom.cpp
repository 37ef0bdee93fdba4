// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Wall_PolySuperellipsoid_PolySuperellipsoidGeom.hpp"

namespace sudodem {

bool Ig2_Wall_PolySuperellipsoid_PolySuperellipsoidGeom::go(const Scene& scene, const PlaneShape& wall,
                                                            const PolySuperellipsoid& s, Contact& c,
                                                            PolySuperellipsoidGeom* geom) const {
  const auto& b = scene.bodies;
  const auto iw = static_cast<std::size_t>(c.id1), ip = static_cast<std::size_t>(c.id2);
  const int ax = wall.axis;
  const Real offset = b.pos[ip][ax] - b.pos[iw][ax];  // mass centre in front of the plane
  const Real side = wall.side(offset, geom);
  const bool isNew = geom == nullptr;
  if (side * offset > s.boundingRadius()) return false;  // cannot reach the plane
  // A new contact needs part of the particle on the active side (not a particle that is
  // wholly behind a one-sided wall).
  if (isNew && side * offset < -s.boundingRadius()) return false;
  Vector3r n = Vector3r::Zero();
  n[ax] = side;
  // Deepest point: the support point in -n (the position is the mass centre, the support
  // point is measured from it).
  const Matrix3r R = b.ori[ip].toRotationMatrix();
  const Vector3r nl = -(R.transpose() * n);
  Real h;
  const Vector3r pl = s.supportPoint(nl, h);
  const Vector3r p2 = b.pos[ip] + R * pl;
  const Real depth = side * (b.pos[iw][ax] - p2[ax]);  // = h - side * offset
  if (!(depth > 0)) return false;
  PolySuperellipsoidGeom& g = isNew ? create(c) : *geom;
  Vector3r p1 = p2;
  p1[ax] = b.pos[iw][ax];
  g.update(scene, c.id1, c.id2, n, p1, p2, depth, 0, isNew, true);
  return true;
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Wall_Superellipse_SuperellipseGeom.hpp"

#include <cmath>

namespace sudodem {

bool Ig2_Wall_Superellipse_SuperellipseGeom::go(const Scene& scene, const PlaneShape& wall, const Superellipse& s,
                                                Contact& c, SuperellipseGeom* geom) const {
  const auto& b = scene.bodies;
  const auto iw = static_cast<std::size_t>(c.id1), ip = static_cast<std::size_t>(c.id2);
  const int ax = wall.axis;
  const Real offset = b.pos[ip][ax] - b.pos[iw][ax];  // centre in front of the line
  const Real side = wall.side(offset, geom);
  const bool isNew = geom == nullptr;
  if (side * offset > s.boundingRadius()) return false;  // cannot reach the line
  // A new contact needs part of the particle on the active side.
  if (isNew && side * offset < -s.boundingRadius()) return false;
  Vector3r n = Vector3r::Zero();
  n[ax] = side;
  const Matrix3r R = b.ori[ip].toRotationMatrix();
  Real h;
  const Vector3r p2 = b.pos[ip] + R * s.supportPoint(-(R.transpose() * n), h);
  const Real depth = side * (b.pos[iw][ax] - p2[ax]);
  if (!(depth > 0)) return false;
  SuperellipseGeom& g = isNew ? create(c) : *geom;
  Vector3r p1 = p2;
  p1[ax] = b.pos[iw][ax];
  const Real theta = std::atan2(n[1], n[0]);
  g.update(scene, c.id1, c.id2, n, theta, p1, p2, depth, 0, isNew, true);
  return true;
}

}  // namespace sudodem

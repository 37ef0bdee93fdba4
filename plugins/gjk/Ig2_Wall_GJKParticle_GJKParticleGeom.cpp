// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Wall_GJKParticle_GJKParticleGeom.hpp"

#include "ContactHint.hpp"

namespace sudodem {

bool Ig2_Wall_GJKParticle_GJKParticleGeom::go(const Scene& scene, const PlaneShape& wall, const GJKParticle& s,
                                              Contact& c, GJKParticleGeom* geom) const {
  const auto& b = scene.bodies;
  const auto iw = static_cast<std::size_t>(c.id1), ip = static_cast<std::size_t>(c.id2);
  const int ax = wall.axis;
  const Real offset = b.pos[ip][ax] - b.pos[iw][ax];  // centre in front of the plane
  const Real side = wall.side(offset, geom);
  const bool isNew = geom == nullptr;
  const Real reach = s.boundingRadius();    // margin included
  if (side * offset > reach) return false;  // cannot reach the plane
  // A new contact needs part of the particle on the active side (not a particle that is
  // wholly behind a one-sided wall).
  if (isNew && side * offset < -reach) return false;
  Vector3r n = Vector3r::Zero();
  n[ax] = side;
  const Matrix3r R = b.ori[ip].toRotationMatrix();
  const Vector3r nl = -(R.transpose() * n);
  // The cheap bound first: most pairs of a wall and a body within its bounding radius of
  // it do not touch.
  if (!(s.supportBound(nl) + s.margin > side * offset)) return false;
  int vertex = isNew ? contact_hint::vertex(c) : geom->warm.hint2;
  const Vector3r core = b.pos[ip] + R * s.supportPointFrom(nl, vertex);
  const Vector3r p2 = core - s.margin * n;             // deepest point of the rounded particle
  const Real depth = side * (b.pos[iw][ax] - p2[ax]);  // = h_core + margin - side * offset
  if (!(depth > 0)) {
    contact_hint::storeVertex(c, vertex);
    return false;
  }
  GJKParticleGeom& g = isNew ? create(c) : *geom;
  g.warm.direction = n;
  g.warm.hint2 = vertex;
  Vector3r p1 = p2;
  p1[ax] = b.pos[iw][ax];
  g.update(scene, c.id1, c.id2, n, p1, p2, depth, 0, isNew, true);
  return true;
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Wall_GJKParticle_GJKParticleGeom.hpp"

#include <algorithm>
#include <cmath>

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
  const Real reach = b.radius[ip];          // boundingRadius() (margin included), as stored at insertion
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
  // A polytope core pushes where it touches: the contact point is the mean of the touching
  // vertices weighted by their own overlaps, so a face resting on the wall is pushed at its
  // centre (one corner would put a spurious torque on it, and a small tilt would move the
  // point from corner to corner), and the point moves continuously as the body rocks. The
  // depth (the force) is the deepest vertex's.
  Vector3r point = p2;
  Real twist = 0;
  const auto& verts = s.coreVertices();
  if (!verts.empty()) {
    Vector3r sum = Vector3r::Zero();
    Real weights = 0, second = 0;
    const Real plane = b.pos[iw][ax] + side * s.margin;  // a core point at this height just touches
    for (const auto& v : verts) {
      const Vector3r x = b.pos[ip] + R * v;
      const Real w = side * (plane - x[ax]);
      if (w > 0) {
        sum += w * x;
        weights += w;
        Vector3r inPlane = x;
        inPlane[ax] = 0;
        second += w * inPlane.squaredNorm();
      }
    }
    if (weights > 0) {
      point = sum / weights - s.margin * n;
      // The touching vertices' weighted r.m.s. distance in the plane from the force point:
      // the arm of the friction against a turn about the normal (0 for one vertex).
      Vector3r mean = sum / weights;
      mean[ax] = 0;
      twist = std::sqrt(std::max<Real>(0, second / weights - mean.squaredNorm()));
    }
  }
  GJKParticleGeom& g = isNew ? create(c) : *geom;
  g.warm.direction = n;
  g.warm.hint2 = vertex;
  const Vector3r p2Spread = point;
  Vector3r p1 = p2Spread;
  p1[ax] = b.pos[iw][ax];
  g.update(scene, c.id1, c.id2, n, p1, p2Spread, depth, 0, isNew, true);
  g.twistRadius = twist;
  return true;
}

}  // namespace sudodem

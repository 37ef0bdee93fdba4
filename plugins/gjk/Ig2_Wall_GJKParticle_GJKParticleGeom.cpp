// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Wall_GJKParticle_GJKParticleGeom.hpp"

#include "ContactHint.hpp"
#include "ContactPatch.hpp"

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
  const Vector3r p2 = core - s.margin * n;       // deepest point of the rounded particle
  Real depth = side * (b.pos[iw][ax] - p2[ax]);  // = h_core + margin - side * offset
  if (!(depth > 0)) {
    contact_hint::storeVertex(c, vertex);
    return false;
  }
  // A face or an edge lying on the wall is pushed inside its patch (ContactPatch.hpp), not at
  // one support point, which would jump between corners (or from a disc's centre to its
  // rim) as the tilt changes sign and rock the body; a vertex keeps the deepest point.
  Vector3r p1 = p2, p2Patch = p2;
  GJKParticle::Feature f;
  s.contactFeature(nl, f);
  if (f.count >= 2) {
    for (int k = 0; k < f.count; ++k) f.p[k] = b.pos[ip] + R * f.p[k];
    Vector3r onWall = b.pos[ip];
    onWall[ax] = b.pos[iw][ax];
    Vector3r centre;
    Real patchDepth = 0;
    if (ContactPatch::onPlane(f.p, f.count, onWall, n, s.margin, centre, patchDepth)) {
      depth = patchDepth;
      p1 = centre;
      p2Patch = centre - depth * n;
    }
  }
  p1[ax] = b.pos[iw][ax];
  GJKParticleGeom& g = isNew ? create(c) : *geom;
  g.warm.direction = n;
  g.warm.hint2 = vertex;
  g.update(scene, c.id1, c.id2, n, p1, p2Patch, depth, 0, isNew, true);
  return true;
}

}  // namespace sudodem

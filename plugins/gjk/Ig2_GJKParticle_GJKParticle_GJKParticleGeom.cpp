// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_GJKParticle_GJKParticle_GJKParticleGeom.hpp"

#include <optional>

#include "ContactPatch.hpp"
#include "CounterAttributes.hpp"
#include "GJKSearch.hpp"

namespace sudodem {

namespace {
/// The step's geometry from the search's answer: the contact patch's force point where the
/// features lie on each other, else GJK's points.
bool finish(const Scene& scene, const GJKParticle& s1, const GJKParticle& s2, const Contact& c,
            const convex::PlacedShape& A, const convex::PlacedShape& B, const convex::Result& r, GJKParticleGeom& g,
            bool isNew);
}  // namespace

void Ig2_GJKParticle_GJKParticle_GJKParticleGeom::declare(Declaration<Ig2_GJKParticle_GJKParticle_GJKParticleGeom>& d) {
  declareCounterAttributes(d);
}

bool Ig2_GJKParticle_GJKParticle_GJKParticleGeom::go(const Scene& scene, const GJKParticle& s1, const GJKParticle& s2,
                                                     Contact& c, GJKParticleGeom* geom) const {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Vector3r d = b.pos[i2] - b.pos[i1];
  // The bodies' bounding radii as stored at insertion (= boundingRadius(), without two
  // virtual calls for each of the many pairs that end here).
  const Real reach1 = b.radius[i1], reach2 = b.radius[i2];
  if (d.squaredNorm() > (reach1 + reach2) * (reach1 + reach2)) return false;
  const bool isNew = geom == nullptr;
  if (s1.ballCore() && s2.ballCore()) {
    // The rounded spheres have radius + margin (within reach1 + reach2 of each other here).
    const Real dist = d.norm();
    const Real depth = reach1 + reach2 - dist;
    if (!(depth > 0)) return false;
    const Vector3r n = dist > 0 ? Vector3r(d / dist) : Vector3r::UnitX();
    GJKParticleGeom& g = isNew ? create(c) : *geom;
    g.warm.direction = n;
    g.update(scene, c.id1, c.id2, n, b.pos[i1] + reach1 * n, b.pos[i2] - reach2 * n, depth, 0, isNew, false);
    return true;
  }
  // A pair without geometry is mostly one that stays apart: its hint direction proves it
  // from the support values, before the rotation matrices are made.
  const bool hintTested = isNew && s1.cheapSupportValue() && s2.cheapSupportValue();
  if (hintTested && gjk_search::hintSeparates(c, s1, b.ori[i1], s2, b.ori[i2], d, s1.margin + s2.margin)) return false;
  // Filled member by member: the aggregate initialisation zeroed each rotation matrix's
  // slot (a string store) before writing it.
  convex::PlacedShape A, B;
  A.shape = &s1;
  A.pos = b.pos[i1];
  A.R = b.ori[i1].toRotationMatrix();
  A.margin = s1.margin;
  A.size = reach1;
  B.shape = &s2;
  B.pos = b.pos[i2];
  B.R = b.ori[i2].toRotationMatrix();
  B.margin = s2.margin;
  B.size = reach2;
  convex::Result r;
  const bool polytopes = !s1.coreVertices().empty() && !s2.coreVertices().empty();
  if (!isNew) {
    // A running contact searches from its own warm start (no std::optional for a fresh one:
    // constructing it cleared its 192 bytes on every call).
    if (!gjk_search::touchKept(c, geom->warm, A, B, counters, r, polytopes)) return false;
    return finish(scene, s1, s2, c, A, B, r, *geom, false);
  }
  std::optional<convex::WarmStart> fresh;
  if (!gjk_search::touchInPlace(c, nullptr, A, B, counters, r, fresh, polytopes, hintTested)) return false;
  GJKParticleGeom& g = create(c);
  g.warm = *fresh;
  return finish(scene, s1, s2, c, A, B, r, g, true);
}

namespace {

bool finish(const Scene& scene, const GJKParticle& s1, const GJKParticle& s2, const Contact& c,
            const convex::PlacedShape& A, const convex::PlacedShape& B, const convex::Result& r, GJKParticleGeom& g,
            bool isNew) {
  // Features lying on each other (face on face, edge on face, parallel edges) are pushed at
  // the overlap-weighted centroid of their patch rather than at GJK's closest points, one
  // point of the patch that jumps across it when the tilt changes sign (ContactPatch.hpp).
  // The features stay in their bodies' frames (the patch projects them from there).
  GJKParticle::Feature f1, f2;
  s1.contactFeature(A.R.transpose() * r.normal, f1);
  if (f1.count >= 2) s2.contactFeature(-(B.R.transpose() * r.normal), f2);
  if (f2.count >= 2) {
    Vector3r centre;
    Real depth = 0, twist = 0;
    const Vector3r mid = 0.5 * (r.point1 + r.point2);
    if (ContactPatch::centre(f1.p, f1.count, A.R, A.pos, f2.p, f2.count, B.R, B.pos, mid, r.normal,
                             s1.margin + s2.margin, centre, depth, twist)) {
      const Vector3r half = 0.5 * depth * r.normal;
      g.update(scene, c.id1, c.id2, r.normal, centre + half, centre - half, depth, r.iterations, isNew, false);
      g.twistRadius = twist;
      return true;
    }
  }
  g.update(scene, c.id1, c.id2, r.normal, r.point1, r.point2, r.depth, r.iterations, isNew, false);
  return true;
}

}  // namespace

}  // namespace sudodem

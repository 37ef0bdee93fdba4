// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_GJKParticle_GJKParticle_GJKParticleGeom.hpp"

#include <algorithm>
#include <typeinfo>

#include "CounterAttributes.hpp"
#include "GJKSearch.hpp"
#include "GJKSphere.hpp"

namespace sudodem {

namespace {

/// Adds, for each vertex of polytope core `a` near the contact plane, its overlap with the
/// rounded `b` (margins mSum) as weight times the vertex position.
void addTouchingVertices(const GJKParticle& a, const convex::PlacedShape& A, const GJKParticle& b,
                         const convex::PlacedShape& B, const Vector3r& mid, const Vector3r& towardsB, Real band,
                         Real mSum, Vector3r& sum, Real& weights) {
  for (const auto& v : a.coreVertices()) {
    const Vector3r x = A.pos + A.R * v;
    if ((x - mid).dot(towardsB) < -band) continue;  // far behind the contact: not touching
    const Real w = mSum - b.facetDistance(B.R.transpose() * (x - B.pos));
    if (w > 0) {
      sum += w * x;
      weights += w;
    }
  }
}

/// Two polytope cores touch over a patch when faces or edges lie against each other (a cube
/// resting on a cube); GJK's closest points are then one arbitrary point of the patch,
/// which moves from step to step as its simplex changes, and its torque rocks bodies that
/// should rest. The contact point is instead the overlap-weighted mean of the vertices of
/// each core that lie within the other's rounded body (face on face: the patch's middle;
/// vertex on face: that vertex), projected onto the plane between the surfaces; where no
/// vertex touches (edge across edge) GJK's point stays.
Vector3r spreadContactPoint(const GJKParticle& s1, const convex::PlacedShape& A, const GJKParticle& s2,
                            const convex::PlacedShape& B, const convex::Result& r) {
  const Vector3r mid = 0.5 * (r.point1 + r.point2);
  const Real mSum = s1.margin + s2.margin;
  const Real band = mSum + std::max<Real>(r.depth, 0);
  Vector3r sum = Vector3r::Zero();
  Real weights = 0;
  addTouchingVertices(s1, A, s2, B, mid, r.normal, band, mSum, sum, weights);
  addTouchingVertices(s2, B, s1, A, mid, -r.normal, band, mSum, sum, weights);
  if (!(weights > 0)) return mid;
  const Vector3r p = sum / weights;
  return p - (p - mid).dot(r.normal) * r.normal;
}

}  // namespace

void Ig2_GJKParticle_GJKParticle_GJKParticleGeom::declare(Declaration<Ig2_GJKParticle_GJKParticle_GJKParticleGeom>& d) {
  declareCounterAttributes(d);
}

bool Ig2_GJKParticle_GJKParticle_GJKParticleGeom::go(const Scene& scene, const GJKParticle& s1, const GJKParticle& s2,
                                                     Contact& c, GJKParticleGeom* geom) const {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Vector3r d = b.pos[i2] - b.pos[i1];
  const Real reach1 = s1.boundingRadius(), reach2 = s2.boundingRadius();
  if (d.squaredNorm() > (reach1 + reach2) * (reach1 + reach2)) return false;
  const bool isNew = geom == nullptr;
  // GJKSphere is final: the type test is a comparison of type_info, cheaper than a cast.
  if (typeid(s1) == typeid(GJKSphere) && typeid(s2) == typeid(GJKSphere)) {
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
  const convex::PlacedShape A{&s1, b.pos[i1], b.ori[i1].toRotationMatrix(), s1.margin, reach1};
  const convex::PlacedShape B{&s2, b.pos[i2], b.ori[i2].toRotationMatrix(), s2.margin, reach2};
  convex::Result r;
  convex::WarmStart warm;
  if (!gjk_search::touch(c, geom, A, B, counters, r, warm)) return false;
  GJKParticleGeom& g = isNew ? create(c) : *geom;
  g.warm = warm;
  if (!s1.coreVertices().empty() && !s2.coreVertices().empty()) {
    const Vector3r p = spreadContactPoint(s1, A, s2, B, r);
    const Vector3r half = 0.5 * r.depth * r.normal;
    g.update(scene, c.id1, c.id2, r.normal, p + half, p - half, r.depth, r.iterations, isNew, false);
    return true;
  }
  g.update(scene, c.id1, c.id2, r.normal, r.point1, r.point2, r.depth, r.iterations, isNew, false);
  return true;
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
// The acceptance test of the GJK/EPA routine (sudodem/ConvexContact.hpp) on the gjk shapes:
// distance, penetration depth, normal and contact points of random pose pairs of random
// polyhedra, cuboids, cylinders and cones against the CGAL checker
// (sudodem/testing/ConvexReference.hpp), and the shapes' mass properties against the
// checker's. The worst errors are printed (std::printf) for the notes.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "GJKCone.hpp"
#include "GJKCuboid.hpp"
#include "GJKCylinder.hpp"
#include "GJKPolyhedron.hpp"
#include "sudodem/ConvexContact.hpp"
#include "sudodem/Registrar.hpp"
#include "sudodem/Rng.hpp"
#include "sudodem/testing/ConvexReference.hpp"

using namespace sudodem;
namespace ref = sudodem::testing;
using nlohmann::json;

namespace {

constexpr Real kPi = std::numbers::pi;

enum class ShapeKind { Polyhedron, Cuboid, Cylinder, Cone };

/// A core shape with its reference point set in its own frame: the exact hull vertices
/// (polyhedron, cuboid) or the hull of N-gons inscribed in the rim circles (cylinder: two
/// circles; cone: one circle and the apex). An N-gon inscribed in a circle of radius r
/// lies within r (1 - cos(pi/N)) of it, and every support value of the inscribed hull is
/// below the true one by at most that (the Hausdorff distance): `eps`.
struct Body {
  ShapeKind kind = ShapeKind::Polyhedron;
  std::shared_ptr<GJKParticle> shape;
  ref::PointSet distancePoints;     ///< for ref::distance (a quadratic program: fine sampling is cheap)
  ref::PointSet penetrationPoints;  ///< for ref::penetration (all |A| |B| differences are hulled: coarse)
  Real distanceEps = 0, penetrationEps = 0;
  bool curved() const { return kind == ShapeKind::Cylinder || kind == ShapeKind::Cone; }
};

// Sampling of the rims. The distance checker is fed 256-gons (eps = r 7.5e-5), the
// penetration checker 16-gons (eps = r 1.9e-2; the exact hull of the 32 x 17 differences
// of a cylinder and a cone takes a few ms, and finer sets made the test too slow).
constexpr int kDistanceGon = 256;
constexpr int kPenetrationGon = 16;

ref::PointSet rim(Real r, Real z, int n, Real phase, ref::PointSet out = {}) {
  for (int i = 0; i < n; ++i) {
    const Real t = phase + 2 * kPi * i / n;
    out.emplace_back(r * std::cos(t), r * std::sin(t), z);
  }
  return out;
}

Real gonEps(Real r, int n) { return r * (1 - std::cos(kPi / n)); }

ref::PointSet curvedPoints(const Body& b, int n, Real phase) {
  if (const auto* c = dynamic_cast<const GJKCone*>(b.shape.get())) {
    ref::PointSet p = rim(c->radius, -0.25 * c->height, n, phase);
    p.emplace_back(0, 0, 0.75 * c->height);
    return p;
  }
  const auto* y = dynamic_cast<const GJKCylinder*>(b.shape.get());
  return rim(y->radius, -0.5 * y->height, n, phase, rim(y->radius, 0.5 * y->height, n, phase));
}

Body makeBody(ShapeKind kind, Rng& rng, int index) {
  Body b;
  b.kind = kind;
  switch (kind) {
    case ShapeKind::Polyhedron: {
      if (index % 3 == 2) {
        // From vertices: a random cloud in an ellipsoid (interior points are dropped by the hull).
        const Vector3r axes(rng.uniform(0.4, 0.9), rng.uniform(0.4, 0.9), rng.uniform(0.4, 0.9));
        json v = json::array();
        for (int i = 0; i < 24; ++i) {
          Vector3r x(rng.normal(0, 1), rng.normal(0, 1), rng.normal(0, 1));
          x = x.normalized() * std::cbrt(rng.uniform(0.3, 1.0));
          v.push_back({axes[0] * x[0] + 0.2, axes[1] * x[1] - 0.1, axes[2] * x[2] + 0.3});
        }
        b.shape = make<GJKPolyhedron>({{"vertices", v}});
      } else {
        // A random Voronoi cell (24-32 vertices).
        const json e = {rng.uniform(0.5, 1.0), rng.uniform(0.5, 1.0), rng.uniform(0.5, 1.0)};
        b.shape = make<GJKPolyhedron>({{"extent", e}, {"seed", index}});
      }
      b.distancePoints = static_cast<const GJKPolyhedron&>(*b.shape).hullVertices();
      break;
    }
    case ShapeKind::Cuboid: {
      const Vector3r e(rng.uniform(0.15, 0.7), rng.uniform(0.15, 0.7), rng.uniform(0.15, 0.7));
      b.shape = make<GJKCuboid>({{"extent", {e[0], e[1], e[2]}}});
      for (int i = 0; i < 8; ++i)
        b.distancePoints.emplace_back((i & 1) ? e[0] : -e[0], (i & 2) ? e[1] : -e[1], (i & 4) ? e[2] : -e[2]);
      break;
    }
    case ShapeKind::Cylinder:
    case ShapeKind::Cone: {
      const Real r = rng.uniform(0.25, 0.6), h = rng.uniform(0.4, 1.4);
      if (kind == ShapeKind::Cylinder)
        b.shape = make<GJKCylinder>({{"radius", r}, {"height", h}});
      else
        b.shape = make<GJKCone>({{"radius", r}, {"height", h}});
      const Real phase = rng.uniform(0, 2 * kPi);
      b.distancePoints = curvedPoints(b, kDistanceGon, phase);
      b.penetrationPoints = curvedPoints(b, kPenetrationGon, phase);
      b.distanceEps = gonEps(r, kDistanceGon);
      b.penetrationEps = gonEps(r, kPenetrationGon);
      return b;
    }
  }
  b.penetrationPoints = b.distancePoints;
  return b;
}

Matrix3r randomRotation(Rng& rng) {
  Quaternionr q(rng.normal(0, 1), rng.normal(0, 1), rng.normal(0, 1), rng.normal(0, 1));
  q.normalize();
  return q.toRotationMatrix();
}

Vector3r randomUnit(Rng& rng) { return Vector3r(rng.normal(0, 1), rng.normal(0, 1), rng.normal(0, 1)).normalized(); }

struct Pose {
  Matrix3r R = Matrix3r::Identity();
  Vector3r pos = Vector3r::Zero();
};

/// The true support value of the placed core along the unit direction d.
Real h(const Body& b, const Pose& p, const Vector3r& d) {
  return b.shape->supportValue(p.R.transpose() * d) + d.dot(p.pos);
}

/// How far the point x (scene frame) is outside the placed core, as a length: the gauge
/// (1 on the surface, growing linearly along rays from the centroid) minus 1, times the
/// bounding radius (a ray's surface point is at most that far from the centroid).
Real outside(const Body& b, const Pose& p, const Vector3r& x) {
  const Real g = b.shape->insideFunction(p.R.transpose() * (x - p.pos));
  return std::max<Real>(0, g - 1) * b.shape->coreBoundingRadius();
}

Real angle(const Vector3r& a, const Vector3r& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

/// Worst errors of one category, absolute and relative to the pair's size.
struct Worst {
  Real abs = 0, rel = 0;
  void add(Real e, Real size) {
    abs = std::max(abs, e);
    rel = std::max(rel, e / size);
  }
};

struct Category {
  explicit Category(const char* n) : name(n) {}
  const char* name;
  int pairs = 0, epa = 0, epaCap = 0, fallback = 0;
  double seconds = 0;    ///< in the CGAL checker
  Worst signedDistance;  ///< |s_gjk - s_ref| (exact) or the violation of the sampling bracket (curved)
  Worst normal;          ///< s_ref - g(n_gjk): how much less the support gap along the GJK normal proves
  Worst witness;         ///< core points off their support planes, outside their cores, or not n * distance apart
  Worst certificate;     ///< separated: |c2 - c1| - g(n_gjk) with true supports (exact for every shape)
  Worst gapVector;       ///< separated, exact: |(c2 - c1) - (pointB - pointA)_ref|
  Real angle = 0;        ///< overlapping, exact, unique nearest facet: angle(n_gjk, n_ref)
  Real bracketUse = 0;   ///< curved: (s_ref - s_gjk) / eps, where in the sampling bracket GJK lies (0..1)
  Worst fallbackSigned, fallbackWitness;
  Worst capTangential;  ///< at EPA's cap: |(c2 - c1) - s n|, the points' offset across the normal  ///< the same errors
                        ///< of the answers EPA gave by a counted fallback
  void print() const {
    std::printf(
        "  %-22s pairs %4d (EPA %4d, EPA cap %3d, fallback %d; CGAL %.2f s)\n"
        "    %s %.3g abs  %.3g rel\n"
        "    normal (support gap)         %.3g abs  %.3g rel\n"
        "    witness points               %.3g abs  %.3g rel\n",
        name, pairs, epa, epaCap, fallback, seconds,
        std::string(name).starts_with("curved") ? "signed dist. off the bracket" : "signed distance err         ",
        signedDistance.abs, signedDistance.rel, normal.abs, normal.rel, witness.abs, witness.rel);
    if (certificate.abs > 0)
      std::printf("    duality gap (exact)          %.3g abs  %.3g rel\n", certificate.abs, certificate.rel);
    if (gapVector.abs > 0)
      std::printf("    gap vector vs CGAL           %.3g abs  %.3g rel\n", gapVector.abs, gapVector.rel);
    if (angle > 0) std::printf("    normal angle vs CGAL         %.3g rad (unique nearest facet)\n", angle);
    if (bracketUse > 0) std::printf("    GJK within bracket   up to %.3g of the sampling tolerance\n", bracketUse);
    if (epaCap > 0)
      std::printf("    EPA cap: points offset across the normal up to %.3g abs  %.3g rel\n", capTangential.abs,
                  capTangential.rel);
    if (fallback > 0)
      std::printf("    fallback answers: signed distance err %.3g rel, witness %.3g rel\n", fallbackSigned.rel,
                  fallbackWitness.rel);
  }
};

}  // namespace

// >= 2000 random pose pairs. Tolerances (delta = Tolerances::relative (1e-9) x size, size
// the larger core bounding radius of the pair, which is also the size GJK's stopping test
// uses):
// - Exact pairs (polyhedra, cuboids): the signed core distance s (distance, or minus the
//   penetration depth) within 2 delta of CGAL's: GJK stops when |v| is within delta of its
//   lower bound, EPA when the least support value is within delta of the nearest face
//   (the second delta covers rounding in the support values, ~1e-15). The normal: the
//   support gap g(n) = -(h_A(n) + h_B(-n)) along the GJK normal is a lower bound of s for
//   every n and equals s at the optimum, so s_ref - g(n_gjk) in [-1e-12, 2 delta]; this is
//   well defined where the normal is not unique (equal overlaps along two facets). Apart,
//   the gap vector c2 - c1 of the core points is unique (the nearest point of A - B to the
//   origin); its error is at most sqrt(2 d e) + e for a distance d approximated within e
//   (the nearest point of a convex set is stable only to the square root), e = 2 delta.
//   The witness points themselves are not unique (parallel faces): checked are that each
//   is on its core's support plane along the normal and inside its core (2 delta), and
//   that c1 - c2 = -s n (apart: c2 - c1 = d n; 2 delta).
// - Curved pairs (a cylinder or cone involved): the inscribed sampled hulls have support
//   values within eps_A + eps_B below the true ones, so the true s lies in
//   [s_ref - eps_A - eps_B, s_ref] (s = max_n g(n), for both signs); GJK's s must lie there
//   within 2 delta, and g(n_gjk) within eps_A + eps_B + 2 delta of s_ref. EPA on round cores
//   may stop at its cap (counted) and answers with the least support overlap seen, good to
//   ~1e-7 of the size (notes/gjkcore.md): 1e-6 size there. Apart, the exact certificate
//   |c2 - c1| - g(n_gjk) (an upper minus a lower bound of the distance, true supports)
//   needs no sampling. The stopping tests bound s, not the support gap along the final
//   normal (see tolW below): on curved cores the certificate and the witness planes get
//   1e-6 size (measured: up to 2.6e-7).
TEST(GjkCgal, RandomPosePairsAgainstCgal) {
  const auto t0 = std::chrono::steady_clock::now();
  Rng rng(20261217);
  std::vector<Body> pool[4];
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 12; ++i) pool[k].push_back(makeBody(static_cast<ShapeKind>(k), rng, i));

  // The pair kinds, cycled; curved penetration is the costly reference (a hull of all
  // differences), so the curved kinds appear less often.
  using K = ShapeKind;
  const std::pair<ShapeKind, ShapeKind> kinds[] = {{K::Polyhedron, K::Polyhedron}, {K::Cuboid, K::Polyhedron},
                                                   {K::Polyhedron, K::Cuboid},     {K::Cuboid, K::Cuboid},
                                                   {K::Polyhedron, K::Polyhedron}, {K::Polyhedron, K::Cuboid},
                                                   {K::Polyhedron, K::Polyhedron}, {K::Cuboid, K::Polyhedron},
                                                   {K::Cylinder, K::Cone},         {K::Cone, K::Cuboid},
                                                   {K::Cylinder, K::Polyhedron},   {K::Cone, K::Polyhedron},
                                                   {K::Cylinder, K::Cylinder},     {K::Cone, K::Cone},
                                                   {K::Cuboid, K::Cylinder},       {K::Cuboid, K::Polyhedron}};
  // The sanitized build checks the same kinds on a tenth of the pairs (the CGAL references
  // are the cost: minutes under AddressSanitizer).
#if defined(__SANITIZE_ADDRESS__)
  constexpr int kPairs = 200;
#else
  constexpr int kPairs = 2000;
#endif

  Category cats[4] = {Category("exact, apart"), Category("exact, overlapping"), Category("curved, apart"),
                      Category("curved, overlapping")};
  convex::Counters counters;
  int failures = 0;
  double refSeconds = 0;
  for (int pair = 0; pair < kPairs; ++pair) {
    const auto [ka, kb] = kinds[pair % std::size(kinds)];
    const Body& A = pool[static_cast<int>(ka)][rng.next() % 12];
    const Body& B = pool[static_cast<int>(kb)][rng.next() % 12];
    Pose pa{randomRotation(rng), Vector3r(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))};
    Pose pb{randomRotation(rng), Vector3r::Zero()};
    // The centres a fraction f of the support extents apart along u: f >= 1 is apart, and
    // f in [0.6, 1.15] gives about as many overlapping as apart pairs.
    const Vector3r u = randomUnit(rng);
    const Real extent = h(A, Pose{pa.R, Vector3r::Zero()}, u) + h(B, Pose{pb.R, Vector3r::Zero()}, -u);
    pb.pos = pa.pos + rng.uniform(0.6, 1.15) * extent * u;
    const Real size = std::max(A.shape->coreBoundingRadius(), B.shape->coreBoundingRadius());
    const Real delta = 1e-9 * size;
    // Margins whose sum exceeds any gap (the centre distance bounds it), so that apart the
    // exact core distance is computed (not only a lower bound, ConvexContact.hpp).
    const Real m = 0.5 * (pb.pos - pa.pos).norm() + 0.01;
    const convex::PlacedShape sa{A.shape.get(), pa.pos, pa.R, m, A.shape->coreBoundingRadius()};
    const convex::PlacedShape sb{B.shape.get(), pb.pos, pb.R, m, B.shape->coreBoundingRadius()};
    convex::WarmStart warm;
    const auto capsBefore = counters.epaIterationLimit.load();
    const convex::Result r = convex::contact(sa, sb, warm, {}, &counters);
    ASSERT_TRUE(r.touching) << "pair " << pair;
    const Real s = r.coreDistance;
    const Vector3r n = r.normal;
    const Vector3r c1 = r.point1 - m * n, c2 = r.point2 + m * n;  // the core points
    const Real g = -(h(A, pa, n) + h(B, pb, -n));

    // The reference: the distance first (cheap); the penetration only for overlapping hulls.
    const bool curved = A.curved() || B.curved();
    const auto tr0 = std::chrono::steady_clock::now();
    const ref::DistanceResult dist = ref::distance(ref::transformed(A.distancePoints, pa.R, pa.pos),
                                                   ref::transformed(B.distancePoints, pb.R, pb.pos));
    Real sRef = dist.distance, eps = A.distanceEps + B.distanceEps;
    ref::PenetrationResult pen;
    if (!dist.separated) {
      pen = ref::penetration(ref::transformed(A.penetrationPoints, pa.R, pa.pos),
                             ref::transformed(B.penetrationPoints, pb.R, pb.pos));
      // The checker's A - B normal points from A to B, as GJK's does.
      sRef = -pen.depth;
      eps = A.penetrationEps + B.penetrationEps;
    }
    const double refTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - tr0).count();
    refSeconds += refTime;

    Category& cat = cats[(curved ? 2 : 0) + (s > 0 ? 0 : 1)];
    cat.seconds += refTime;
    ++cat.pairs;
    cat.epa += r.usedEpa;
    cat.fallback += r.fallback;
    const bool capped = counters.epaIterationLimit.load() > capsBefore;
    cat.epaCap += capped;
    const Real tol = 2 * delta + (capped && curved ? 1e-6 * size : 0);
    // The stopping tests bound the distance (depth) through the best bound along any
    // direction seen, not along the final normal: on a curved surface the support gap (or
    // overlap) along the final normal (GJK's last v, EPA's nearest face) misses the optimum
    // by a function of its small angle error, so the witness planes and the certificate get
    // 1e-6 size there (measured: 2.5e-8 apart, 2.6e-7 overlapping, a cone rim on a box face).
    const Real tolW = curved ? 1e-6 * size : tol;

    Real sErr, nErr;
    if (!curved) {
      sErr = std::abs(s - sRef);
      nErr = sRef - g;
    } else {
      sErr = std::max<Real>({0, s - sRef, (sRef - eps) - s});
      nErr = std::max<Real>(0, sRef - g - eps);
    }
    if (r.fallback) {
      // EPA could not expand its polytope (counted in Counters::epaFallback): its answer is
      // the nearest face so far, a lower bound of the depth. Reported; their number is
      // asserted (zero) below.
      cat.fallbackSigned.add(sErr, size);
      cat.fallbackWitness.add(std::max<Real>({std::abs(h(A, pa, n) - n.dot(c1)), std::abs(h(B, pb, -n) + n.dot(c2))}),
                              size);
      continue;
    }
    if (curved) cat.bracketUse = std::max(cat.bracketUse, (sRef - s) / eps);
    cat.signedDistance.add(sErr, size);
    cat.normal.add(std::abs(nErr), size);
    const Real wErr =
        std::max<Real>({std::abs(h(A, pa, n) - n.dot(c1)), std::abs(h(B, pb, -n) + n.dot(c2)), outside(A, pa, c1),
                        outside(B, pb, c2), capped ? std::abs(n.dot(c2 - c1) - s) : (c2 - c1 - s * n).norm()});
    // At EPA's cap the answer is the least support overlap seen and its support pair: each
    // point on its support plane, their difference along n the depth, but not parallel to
    // n (flat faces: any pair of points of the two faces). Reported, not asserted.
    if (capped) cat.capTangential.add((c2 - c1 - s * n).norm(), size);
    cat.witness.add(wErr, size);
    bool ok = sErr <= tol && nErr <= tolW && nErr >= -1e-12 * size && wErr <= tolW;
    if (s > 0) {
      const Real cert = (c2 - c1).norm() - g;
      cat.certificate.add(std::max<Real>(cert, 1e-300), size);
      ok = ok && cert <= tolW;
      if (!curved && dist.separated) {
        const Real gapErr = (c2 - c1 - (dist.pointB - dist.pointA)).norm();
        cat.gapVector.add(std::max<Real>(gapErr, 1e-300), size);
        ok = ok && gapErr <= std::sqrt(2 * sRef * tol) + tol;
      }
    } else if (!curved && pen.overlapping && pen.nearestPlanes == 1) {
      cat.angle = std::max(cat.angle, angle(n, pen.normal));
    }
    if (!ok && ++failures <= 300)
      ADD_FAILURE() << "pair " << pair << " (" << static_cast<int>(ka) << "," << static_cast<int>(kb) << "): sErr "
                    << sErr << " nErr " << nErr << " s_gjk " << s << " s_ref " << sRef << " eps " << eps << " g(n) "
                    << g << " witness err " << wErr << " (" << std::abs(h(A, pa, n) - n.dot(c1)) << " "
                    << std::abs(h(B, pb, -n) + n.dot(c2)) << " " << outside(A, pa, c1) << " " << outside(B, pb, c2)
                    << " " << (c2 - c1 - s * n).norm() << ") tol " << tol << " iterations " << r.iterations << " epa "
                    << r.usedEpa << " fallback " << r.fallback;
  }
  EXPECT_EQ(failures, 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "GJK/EPA vs CGAL: %d pose pairs in %.2f s (CGAL %.2f s); counters: EPA %lld, EPA cap %lld, "
      "fallback %lld, GJK cap %lld\n",
      kPairs, seconds, refSeconds, static_cast<long long>(counters.epa.load()),
      static_cast<long long>(counters.epaIterationLimit.load()), static_cast<long long>(counters.epaFallback.load()),
      static_cast<long long>(counters.gjkIterationLimit.load()));
  for (const auto& c : cats) c.print();
  EXPECT_EQ(counters.gjkIterationLimit.load(), 0);
  // EPA expanded every polytope (before its near-coplanar faces counted as seen, 46 of the
  // 566 curved overlapping pairs ended Stuck, with depth errors up to 0.45 % of the size).
  EXPECT_EQ(counters.epaFallback.load(), 0);
  // Both regimes occur in comparable numbers, in both families.
  for (int k = 0; k < 4; k += 2) {
    EXPECT_GT(cats[k].pairs, cats[k + 1].pairs / 2) << cats[k].name;
    EXPECT_GT(cats[k + 1].pairs, cats[k].pairs / 2) << cats[k + 1].name;
  }
}

// GJKPolyhedron's volume, centroid and inertia against the checker's integration of the
// same points' hull (CGAL hull, Tonon's tetrahedra): both are closed forms in double
// precision, so they agree to rounding; tolerance 1e-9 relative (volume: of the volume;
// centroid: of the size; inertia: of the trace). Random cells (the hull vertices in the
// principal frame: centroid 0, inertia diagonal = the principal moments) and random clouds
// given as vertices (the input frame: inputCentroid(), inputInertia()).
TEST(GjkCgal, PolyhedronMassPropertiesMatchCgal) {
  Rng rng(4242);
  Real worstV = 0, worstC = 0, worstI = 0;
  for (int i = 0; i < 16; ++i) {
    std::shared_ptr<GJKPolyhedron> p;
    ref::PointSet input;
    if (i % 2 == 0) {
      const json e = {rng.uniform(0.3, 2.0), rng.uniform(0.3, 2.0), rng.uniform(0.3, 2.0)};
      p = make<GJKPolyhedron>({{"extent", e}, {"seed", 100 + i}});
    } else {
      const Vector3r shift(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
      const Matrix3r R = randomRotation(rng);
      const Vector3r axes(rng.uniform(0.2, 1.5), rng.uniform(0.2, 1.5), rng.uniform(0.2, 1.5));
      json v = json::array();
      for (int k = 0; k < 10 + 4 * i; ++k) {
        const Vector3r x = R * randomUnit(rng).cwiseProduct(axes) * rng.uniform(0.5, 1.0) + shift;
        input.push_back(x);
        v.push_back({x[0], x[1], x[2]});
      }
      p = make<GJKPolyhedron>({{"vertices", v}});
    }
    const Real size = p->coreBoundingRadius();
    const MassProperties own = p->massProperties(1);
    {
      const ref::MassProperties m = ref::massProperties(p->hullVertices());
      EXPECT_EQ(m.vertices, static_cast<int>(p->hullVertices().size())) << i;
      const Matrix3r I = own.inertia.asDiagonal();
      worstV = std::max(worstV, std::abs(own.mass - m.volume) / m.volume);
      worstC = std::max(worstC, m.centroid.norm() / size);
      worstI = std::max(worstI, (I - m.inertia).cwiseAbs().maxCoeff() / m.inertia.trace());
    }
    if (!input.empty()) {
      const ref::MassProperties m = ref::massProperties(input);
      worstV = std::max(worstV, std::abs(p->volume() - m.volume) / m.volume);
      worstC = std::max(worstC, (p->inputCentroid() - m.centroid).norm() / size);
      worstI = std::max(worstI, (p->inputInertia() - m.inertia).cwiseAbs().maxCoeff() / m.inertia.trace());
    }
  }
  std::printf("GJKPolyhedron mass properties vs CGAL (16 hulls): volume %.3g, centroid %.3g, inertia %.3g (relative)\n",
              worstV, worstC, worstI);
  EXPECT_LE(worstV, 1e-9);
  EXPECT_LE(worstC, 1e-9);
  EXPECT_LE(worstI, 1e-9);
}

// The cone's and cylinder's closed forms against hulls of N-gons: the hull of N-gons
// inscribed in the rims lies inside the shape, the hull of the circumscribed N-gons
// (radius r / cos(pi/N)) holds it. Volume and the moments about the shape's axes through
// its centroid (a pyramid's or prism's centroid is where the cone's or cylinder's is, by
// the same 1/4 and 1/2 heights) grow with the set, so the closed forms must lie between
// the two hulls' values (slack 1e-12 relative for rounding), which differ by about
// 2 (pi/N)^2 relative (N = 200: 5e-4). Each point is jittered by 1e-7 relative, inwards
// for the inscribed set and outwards for the circumscribed one (radius by 1e-7 (1 + u),
// height by 1e-7 u, u in [0, 1): a cone's slant moves by a quarter of the height's share,
// so the inclusions hold): no exactly coplanar rims, which the checker's first hull
// (CGAL 5.5's vertices/triangles overload on rounded coplanar points) got wrong. The
// checker's inertia is about its hull's centroid (1e-8 off the axis then): the parallel
// axes term (1e-16 relative) is within the slack.
TEST(GjkCgal, ConeAndCylinderClosedFormsBetweenSampledHulls) {
  constexpr int kN = 200;
  const Real grow = 1 / std::cos(kPi / kN);
  Rng rng(99);
  auto jitter = [&](ref::PointSet p, Real sense) {
    for (auto& x : p) {
      const Real fr = 1 + sense * 1e-7 * (1 + rng.uniform01()), fz = 1 + sense * 1e-7 * rng.uniform01();
      x = Vector3r(fr * x[0], fr * x[1], fz * x[2]);
    }
    return p;
  };
  Real worstGap = 0;
  auto check = [&](const GJKParticle& s, const ref::PointSet& in, const ref::PointSet& out, const char* what) {
    const MassProperties own = s.massProperties(1);
    const ref::MassProperties a = ref::massProperties(jitter(in, -1)), b = ref::massProperties(jitter(out, 1));
    const Real slack = 1e-12;
    EXPECT_GE(own.mass, a.volume * (1 - slack)) << what;
    EXPECT_LE(own.mass, b.volume * (1 + slack)) << what;
    EXPECT_LE(a.centroid.norm(), 1e-6) << what;
    EXPECT_LE(b.centroid.norm(), 1e-6) << what;
    worstGap = std::max(worstGap, (b.volume - a.volume) / own.mass);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(own.inertia[k], a.inertia(k, k) * (1 - slack)) << what << " axis " << k;
      EXPECT_LE(own.inertia[k], b.inertia(k, k) * (1 + slack)) << what << " axis " << k;
      worstGap = std::max(worstGap, (b.inertia(k, k) - a.inertia(k, k)) / own.inertia[k]);
    }
  };
  {
    auto c = make<GJKCone>({{"radius", 0.45}, {"height", 1.3}});
    ref::PointSet in = rim(0.45, -0.325, kN, 0.1), out = rim(0.45 * grow, -0.325, kN, 0.1);
    in.emplace_back(0, 0, 0.975);
    out.emplace_back(0, 0, 0.975);
    check(*c, in, out, "cone");
  }
  {
    auto y = make<GJKCylinder>({{"radius", 0.35}, {"height", 0.9}});
    check(*y, rim(0.35, -0.45, kN, 0.2, rim(0.35, 0.45, kN, 0.2)),
          rim(0.35 * grow, -0.45, kN, 0.2, rim(0.35 * grow, 0.45, kN, 0.2)), "cylinder");
  }
  std::printf("cone/cylinder closed forms between the %d-gon hulls (bracket width up to %.3g relative)\n", kN,
              worstGap);
}

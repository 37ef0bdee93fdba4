// SPDX-License-Identifier: GPL-3.0-or-later
// The SDK's GJK/EPA routine (sudodem/ConvexContact.hpp) against closed forms (spheres,
// boxes) and against brute-force references on small point-set hulls: the distance between
// hulls as the minimum over all vertices, edges and triangles of their Minkowski difference,
// the penetration as the minimum over the difference's facets, both found by enumeration.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <random>
#include <utility>
#include <vector>

#include "sudodem/ConvexContact.hpp"

namespace sudodem::convex {
namespace {

/// A point core: with a margin, a sphere.
class PointCore : public ConvexShape {
 public:
  Vector3r supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const override {
    (void)n;
    h = 0;
    if (J != nullptr) J->setZero();
    return Vector3r::Zero();
  }
  Vector3r supportPointFrom(const Vector3r&, int&) const override { return Vector3r::Zero(); }
  Real inscribedRadius() const override { return 0; }
  Real insideFunction(const Vector3r& x) const override { return x.squaredNorm() > 0 ? 2 : 0; }
  Real volume() const override { return 0; }
  MassProperties massProperties(Real) const override { return {}; }
  Real boundingRadius() const override { return 0; }
};

/// A cuboid core with half extents h: support = componentwise sign.
class BoxCore : public ConvexShape {
 public:
  explicit BoxCore(const Vector3r& half) : h(half) {}
  Vector3r h;
  Vector3r supportPoint(const Vector3r& n, Real& hv, Matrix3r* J) const override {
    int hint = -1;
    const Vector3r p = supportPointFrom(n, hint);
    hv = n.dot(p);
    if (J != nullptr) J->setZero();
    return p;
  }
  Vector3r supportPointFrom(const Vector3r& d, int&) const override {
    return Vector3r(d[0] >= 0 ? h[0] : -h[0], d[1] >= 0 ? h[1] : -h[1], d[2] >= 0 ? h[2] : -h[2]);
  }
  Real inscribedRadius() const override { return h.minCoeff(); }
  Real insideFunction(const Vector3r& x) const override { return x.cwiseQuotient(h).cwiseAbs().maxCoeff(); }
  Real volume() const override { return 8 * h.prod(); }
  MassProperties massProperties(Real) const override { return {}; }
  Real boundingRadius() const override { return h.norm(); }
};

/// The hull of a vertex list, support by brute force (the first vertex wins ties).
class HullCore : public ConvexShape {
 public:
  explicit HullCore(std::vector<Vector3r> vertices) : v(std::move(vertices)) {}
  std::vector<Vector3r> v;
  Vector3r supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const override {
    int hint = -1;
    const Vector3r p = supportPointFrom(n, hint);
    h = n.dot(p);
    if (J != nullptr) J->setZero();
    return p;
  }
  Vector3r supportPointFrom(const Vector3r& d, int& hint) const override {
    int best = 0;
    for (int i = 1; i < static_cast<int>(v.size()); ++i)
      if (d.dot(v[i]) > d.dot(v[best])) best = i;
    hint = best;
    return v[best];
  }
  Real inscribedRadius() const override { return 0; }
  Real insideFunction(const Vector3r&) const override { return 1; }
  Real volume() const override { return 0; }
  MassProperties massProperties(Real) const override { return {}; }
  Real boundingRadius() const override {
    Real r = 0;
    for (const Vector3r& x : v) r = std::max(r, x.norm());
    return r;
  }
};

/// An ellipsoid core with semi-axes e (a ball when they are equal): a round core, which
/// GJK approaches with ever smaller steps and EPA only approximates by its polytope.
class EllipsoidCore : public ConvexShape {
 public:
  explicit EllipsoidCore(const Vector3r& semiAxes) : e(semiAxes) {}
  Vector3r e;
  Vector3r supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const override {
    int hint = -1;
    const Vector3r p = supportPointFrom(n, hint);
    h = n.dot(p);
    if (J != nullptr) J->setZero();
    return p;
  }
  Vector3r supportPointFrom(const Vector3r& d, int&) const override {
    const Vector3r q = e.cwiseProduct(d);
    return e.cwiseProduct(q) / q.norm();
  }
  Real inscribedRadius() const override { return e.minCoeff(); }
  Real insideFunction(const Vector3r& x) const override { return x.cwiseQuotient(e).squaredNorm(); }
  Real volume() const override { return 0; }
  MassProperties massProperties(Real) const override { return {}; }
  Real boundingRadius() const override { return e.maxCoeff(); }
};

PlacedShape placed(const ConvexShape& s, const Vector3r& pos, Real margin, const Matrix3r& R = Matrix3r::Identity(),
                   Real size = 1) {
  PlacedShape p;
  p.shape = &s;
  p.pos = pos;
  p.R = R;
  p.margin = margin;
  p.size = size;
  return p;
}

Result run(const PlacedShape& a, const PlacedShape& b, Counters* c = nullptr) {
  WarmStart w;
  return contact(a, b, w, Tolerances{}, c);
}

// ---- closed forms ----------------------------------------------------------------------

// Spheres (point cores, radius = margin): distance, depth, normal and surface points are
// exact (tolerance 1e-14: rounding only).
TEST(ConvexContact, SphereSphereClosedForm) {
  PointCore p;
  const Vector3r x1(0.1, -0.2, 0.3), x2(0.6, 0.2, 0.1);
  const Real r1 = 0.5, r2 = 0.3;
  const Real L = (x2 - x1).norm();
  const Vector3r n = (x2 - x1) / L;
  const Result r = run(placed(p, x1, r1), placed(p, x2, r2));
  ASSERT_TRUE(r.touching);
  EXPECT_FALSE(r.usedEpa);
  EXPECT_NEAR(r.coreDistance, L, 1e-14);
  EXPECT_NEAR(r.depth, r1 + r2 - L, 1e-14);
  EXPECT_LT((r.normal - n).norm(), 1e-14);
  EXPECT_LT((r.point1 - (x1 + r1 * n)).norm(), 1e-14);
  EXPECT_LT((r.point2 - (x2 - r2 * n)).norm(), 1e-14);

  // apart: not touching, the first support pair already proves it
  const Result far = run(placed(p, x1, r1), placed(p, x1 + Vector3r(0, 0.9, 0), r2));
  EXPECT_FALSE(far.touching);
  EXPECT_EQ(far.iterations, 1);
  EXPECT_NEAR(far.coreDistance, 0.9, 1e-14);
  EXPECT_LT((far.normal - Vector3r::UnitY()).norm(), 1e-14);
}

// Concentric spheres: the cores' difference is a single point, EPA has nothing to expand;
// the counted fallback keeps the contact with depth r1 + r2 and a unit normal.
TEST(ConvexContact, ConcentricSpheresFallBack) {
  PointCore p;
  Counters c;
  const Result r = run(placed(p, Vector3r(1, 2, 3), 0.4), placed(p, Vector3r(1, 2, 3), 0.2), &c);
  ASSERT_TRUE(r.touching);
  EXPECT_TRUE(r.fallback);
  EXPECT_NEAR(r.depth, 0.6, 1e-15);
  EXPECT_NEAR(r.normal.norm(), 1, 1e-15);
  EXPECT_TRUE(r.point1.allFinite() && r.point2.allFinite());
  EXPECT_EQ(c.epa.load(), 1);
  EXPECT_EQ(c.epaFallback.load(), 1);
}

// Aligned boxes face to face, apart by g but touching through the margins: the core
// distance is g exactly, the points lie on the rounded faces, above each other.
TEST(ConvexContact, BoxBoxFaceFaceSeparated) {
  BoxCore A(Vector3r(1, 1, 1)), B(Vector3r(1, 1, 1));
  const Real g = 0.06, m = 0.05;
  const Result r = run(placed(A, Vector3r::Zero(), m), placed(B, Vector3r(2 + g, 0.3, 0.2), m));
  ASSERT_TRUE(r.touching);
  EXPECT_FALSE(r.usedEpa);
  EXPECT_NEAR(r.coreDistance, g, 1e-14);
  EXPECT_NEAR(r.depth, 2 * m - g, 1e-14);
  EXPECT_LT((r.normal - Vector3r::UnitX()).norm(), 1e-14);
  EXPECT_NEAR(r.point1.x(), 1 + m, 1e-14);
  EXPECT_NEAR(r.point2.x(), 1 + g - m, 1e-14);
  EXPECT_LT((r.point1 - r.point2 - r.depth * r.normal).norm(), 1e-14);
  // on the overlap of the two faces
  EXPECT_GE(r.point1.y(), -0.7 - 1e-14);
  EXPECT_LE(r.point1.y(), 1 + 1e-14);
  EXPECT_GE(r.point1.z(), -0.8 - 1e-14);
  EXPECT_LE(r.point1.z(), 1 + 1e-14);
}

// Aligned boxes whose cores overlap by delta along x (the least of the three overlaps):
// EPA gives delta exactly (relative 1e-9, the routine's tolerance; the box faces are planes
// of the polytope, so in practice to rounding), normal +x; the same in a turned frame.
TEST(ConvexContact, BoxBoxOverlapExact) {
  BoxCore A(Vector3r(1, 2, 3)), B(Vector3r(0.5, 1, 1.5));
  const Real delta = 0.05, m1 = 0.01, m2 = 0.02;
  const Vector3r xb(1.5 - delta, 0.2, -0.1);
  Counters c;
  const Result r = run(placed(A, Vector3r::Zero(), m1), placed(B, xb, m2), &c);
  ASSERT_TRUE(r.touching);
  EXPECT_TRUE(r.usedEpa);
  EXPECT_FALSE(r.fallback);
  EXPECT_NEAR(-r.coreDistance, delta, 1e-9 * delta);
  EXPECT_NEAR(r.depth, m1 + m2 + delta, 1e-9 * delta);
  EXPECT_LT((r.normal - Vector3r::UnitX()).norm(), 1e-12);
  EXPECT_NEAR(r.point1.x(), 1 + m1, 1e-12);
  EXPECT_NEAR(r.point2.x(), 1 - delta - m2, 1e-12);
  EXPECT_EQ(c.epa.load(), 1);

  const Matrix3r Q = (AngleAxisr(0.7, Vector3r(1, 2, -1).normalized()) * AngleAxisr(-0.3, Vector3r::UnitZ())).matrix();
  const Vector3r shift(3, -1, 2);
  const Result t = run(placed(A, shift, m1, Q), placed(B, shift + Q * xb, m2, Q));
  ASSERT_TRUE(t.touching);
  EXPECT_NEAR(-t.coreDistance, delta, 1e-9 * delta);
  EXPECT_LT((t.normal - Q * Vector3r::UnitX()).norm(), 1e-9);
}

/// A box turned so that its corner (1,1,1)h points along -x, with a twist about x.
Matrix3r cornerDown() {
  const Vector3r u = Vector3r(1, 1, 1).normalized(), t = -Vector3r::UnitX();
  const AngleAxisr q(std::acos(u.dot(t)), u.cross(t).normalized());
  return (AngleAxisr(0.3, Vector3r::UnitX()) * q).matrix();
}

// A corner of box B in front of the centre of a face of box A: distance g (separated) and
// penetration delta (the corner pokes in) along x, exactly.
TEST(ConvexContact, RotatedBoxVertexFace) {
  BoxCore A(Vector3r(1, 1, 1)), B(Vector3r(0.5, 0.5, 0.5));
  const Matrix3r R = cornerDown();
  const Real reach = 0.5 * std::sqrt(3.0);
  const Real m = 0.1;
  {
    const Real g = 0.03;
    const Result r = run(placed(A, Vector3r::Zero(), m), placed(B, Vector3r(1 + g + reach, 0, 0), m, R));
    ASSERT_TRUE(r.touching);
    EXPECT_FALSE(r.usedEpa);
    EXPECT_NEAR(r.coreDistance, g, 1e-12);
    EXPECT_LT((r.normal - Vector3r::UnitX()).norm(), 1e-9);
    EXPECT_LT((r.point2 + m * r.normal - Vector3r(1 + g, 0, 0)).norm(), 1e-9);  // the corner
  }
  {
    const Real delta = 0.02;
    const Result r = run(placed(A, Vector3r::Zero(), m), placed(B, Vector3r(1 - delta + reach, 0, 0), m, R));
    ASSERT_TRUE(r.touching);
    EXPECT_TRUE(r.usedEpa);
    EXPECT_FALSE(r.fallback);
    EXPECT_NEAR(-r.coreDistance, delta, 1e-9);
    EXPECT_NEAR(r.depth, 2 * m + delta, 1e-9);
    EXPECT_LT((r.normal - Vector3r::UnitX()).norm(), 1e-9);
    EXPECT_LT((r.point2 + m * r.normal - Vector3r(1 - delta, 0, 0)).norm(), 1e-9);
  }
}

// Swapping the bodies gives the same depth, the opposite normal and swapped points.
TEST(ConvexContact, SwappedBodiesMirror) {
  BoxCore A(Vector3r(1, 0.7, 0.4)), B(Vector3r(0.5, 0.6, 0.3));
  const Matrix3r Ra = AngleAxisr(0.4, Vector3r(0, 1, 1).normalized()).matrix();
  const Matrix3r Rb = AngleAxisr(-1.1, Vector3r(1, 0.2, 0.3).normalized()).matrix();
  for (const Real dx : {1.75, 1.3, 0.9}) {  // through the margins, shallow and deep core overlap
    const PlacedShape a = placed(A, Vector3r(0.1, 0, 0), 0.05, Ra),
                      b = placed(B, Vector3r(0.1 + dx, 0.2, 0.1), 0.03, Rb);
    const Result r = run(a, b), s = run(b, a);
    ASSERT_TRUE(r.touching) << dx;
    ASSERT_TRUE(s.touching) << dx;
    EXPECT_NEAR(r.depth, s.depth, 1e-9) << dx;
    EXPECT_LT((r.normal + s.normal).norm(), 1e-6) << dx;
    // the points are unique along the normal only (an edge on a face touches along a segment)
    EXPECT_NEAR(r.normal.dot(r.point1 - s.point2), 0, 1e-9) << dx;
    EXPECT_NEAR(r.normal.dot(r.point2 - s.point1), 0, 1e-9) << dx;
  }
}

// Cores overlapping by far more than the margins: the contact stays, with the depth and
// direction of the least overlap; coincident centres too.
TEST(ConvexContact, DeepOverlapKept) {
  BoxCore A(Vector3r(1, 1, 1)), B(Vector3r(1, 1, 1));
  const Real m = 0.05;
  const Result r = run(placed(A, Vector3r::Zero(), m), placed(B, Vector3r(0.5, 0.1, 0.05), m));
  ASSERT_TRUE(r.touching);
  EXPECT_NEAR(r.depth, 2 * m + 1.5, 1e-9);
  EXPECT_LT((r.normal - Vector3r::UnitX()).norm(), 1e-9);

  BoxCore C(Vector3r(1, 2, 3)), D(Vector3r(0.5, 0.5, 0.5));
  const Result s = run(placed(C, Vector3r(1, 1, 1), m), placed(D, Vector3r(1, 1, 1), m));
  ASSERT_TRUE(s.touching);
  EXPECT_NEAR(s.depth, 2 * m + 1.5, 1e-9);
  EXPECT_NEAR(std::abs(s.normal.x()), 1, 1e-9);

  // a point core (sphere) deep inside a box core leaves through the nearest face
  PointCore p;
  const Result t = run(placed(A, Vector3r::Zero(), m), placed(p, Vector3r(0.3, 0.1, 0), 0.2));
  ASSERT_TRUE(t.touching);
  EXPECT_NEAR(t.depth, m + 0.2 + 0.7, 1e-9);
  EXPECT_LT((t.normal - Vector3r::UnitX()).norm(), 1e-9);
  EXPECT_LT((t.point2 - Vector3r(0.3 - 0.2, 0.1, 0)).norm(), 1e-9);
}

// Two flat square plates overlapping in one plane: the cores' difference is flat, EPA
// cannot grow a tetrahedron; the fallback finds zero core penetration along the plane's
// normal (the least overlap of any direction), depth = m1 + m2.
TEST(ConvexContact, FlatCoresFallBack) {
  BoxCore A(Vector3r(1, 1, 0)), B(Vector3r(1, 1, 0));
  const Matrix3r R = AngleAxisr(0.5, Vector3r(1, -1, 0.3).normalized()).matrix();
  Counters c;
  const Result r = run(placed(A, Vector3r::Zero(), 0.1, R), placed(B, R * Vector3r(0.8, 0.3, 0), 0.1, R), &c);
  ASSERT_TRUE(r.touching);
  EXPECT_NEAR(r.depth, 0.2, 1e-9);
  EXPECT_NEAR(std::abs(r.normal.dot(R * Vector3r::UnitZ())), 1, 1e-9);
  EXPECT_TRUE(r.point1.allFinite() && r.point2.allFinite());
  EXPECT_EQ(c.epaFallback.load(), r.fallback ? 1 : 0);
}

// Ball cores (radii 1 and 0.5, margins 0.05): apart, GJK gives L - 1.5 to its tolerance
// (1e-9 of the size); overlapping, EPA on round cores may stop at its iteration cap
// (counted, not a fallback), the answer then the least support overlap seen: never below
// the true penetration, within 1e-6 of it (measured: < 1e-7) and the normal within 1e-3 rad
// of the centre line (measured: < 3e-4).
TEST(ConvexContact, BallCores) {
  EllipsoidCore A(Vector3r(1, 1, 1)), B(Vector3r(0.5, 0.5, 0.5));
  const Vector3r dir = Vector3r(1, 0.01, 0.02).normalized();
  for (const Real L : {1.6, 1.51, 1.49, 1.4, 1.0}) {
    Counters c;
    WarmStart w;
    const Result r = contact(placed(A, Vector3r::Zero(), 0.05), placed(B, L * dir, 0.05), w, Tolerances{}, &c);
    ASSERT_TRUE(r.touching) << L;
    EXPECT_FALSE(r.fallback) << L;
    EXPECT_EQ(c.epaFallback.load(), 0);
    EXPECT_LT((r.normal - dir).norm(), 1e-3) << L;
    if (L > 1.5) {
      EXPECT_NEAR(r.coreDistance, L - 1.5, 1e-9) << L;
      EXPECT_LT((r.normal - dir).norm(), 1e-6) << L;
    } else {
      EXPECT_TRUE(r.usedEpa) << L;
      EXPECT_LE(r.coreDistance, L - 1.5 + 1e-12) << L;  // the overlap along a real direction
      EXPECT_NEAR(r.coreDistance, L - 1.5, 1e-6) << L;
    }
    // warm: the same answer to the same tolerances
    const Result r2 = contact(placed(A, Vector3r::Zero(), 0.05), placed(B, L * dir, 0.05), w, Tolerances{}, &c);
    EXPECT_NEAR(r2.coreDistance, L - 1.5, L > 1.5 ? 1e-9 : 1e-6) << L;
    EXPECT_LT((r2.normal - dir).norm(), 1e-3) << L;
  }
}

// Ellipsoid cores turned against each other, apart: the distance agrees with a
// tight-tolerance run (relative 1e-13) to the default tolerance, 1e-9.
TEST(ConvexContact, EllipsoidCoresConverge) {
  EllipsoidCore A(Vector3r(1, 0.5, 0.3)), B(Vector3r(0.4, 0.8, 0.5));
  const Matrix3r Ra = AngleAxisr(0.4, Vector3r(1, 2, 3).normalized()).matrix();
  const Matrix3r Rb = AngleAxisr(-0.9, Vector3r(2, -1, 1).normalized()).matrix();
  Tolerances tight;
  tight.relative = 1e-13;
  tight.maxGjkIterations = 1000;
  for (const Real x : {1.9, 1.7, 1.45}) {
    const PlacedShape a = placed(A, Vector3r::Zero(), 0.5, Ra), b = placed(B, Vector3r(x, 0.2, 0.1), 0.5, Rb);
    WarmStart w1, w2;
    Counters c;
    const Result r = contact(a, b, w1, Tolerances{}, &c), t = contact(a, b, w2, tight);
    ASSERT_FALSE(r.usedEpa) << x;
    EXPECT_EQ(c.gjkIterationLimit.load(), 0) << x;
    EXPECT_NEAR(r.coreDistance, t.coreDistance, 1e-9) << x;
    EXPECT_LT((r.normal - t.normal).norm(), 1e-4) << x;
    std::printf("[ConvexContact] ellipsoids apart %.4f: %d support pairs (tight tolerance: %d)\n", t.coreDistance,
                r.iterations, t.iterations);
  }
}

// ---- warm start, fast exit, separatedAlong, counters, determinism ----------------------

std::vector<Vector3r> randomHull(std::mt19937_64& rng, int n, const Vector3r& scale) {
  std::normal_distribution<Real> g(0, 1);
  std::uniform_real_distribution<Real> u(0.5, 1);
  std::vector<Vector3r> v;
  for (int i = 0; i < n; ++i) {
    Vector3r d(g(rng), g(rng), g(rng));
    v.push_back(u(rng) * d.normalized().cwiseProduct(scale));
  }
  return v;
}

Matrix3r randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<Real> g(0, 1);
  Quaternionr q(g(rng), g(rng), g(rng), g(rng));
  q.normalize();
  return q.toRotationMatrix();
}

Vector3r randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<Real> g(0, 1);
  return Vector3r(g(rng), g(rng), g(rng)).normalized();
}

// Warm starts from the last direction and hints cost fewer support pairs than cold starts
// from the centre line (summed over random poses of hulls touching through margins).
TEST(ConvexContact, WarmStartReducesIterations) {
  std::mt19937_64 rng(7);
  int cold = 0, warmIt = 0;
  for (int k = 0; k < 30; ++k) {
    HullCore A(randomHull(rng, 12, Vector3r(1, 0.7, 0.5))), B(randomHull(rng, 12, Vector3r(0.8, 0.8, 0.4)));
    const PlacedShape a = placed(A, Vector3r::Zero(), 0.3, randomRotation(rng));
    const PlacedShape b = placed(B, 1.6 * randomUnit(rng), 0.3, randomRotation(rng));
    WarmStart w;
    const Result r0 = contact(a, b, w, Tolerances{});
    const Result r1 = contact(a, b, w, Tolerances{});
    cold += r0.iterations;
    warmIt += r1.iterations;
    EXPECT_EQ(r0.touching, r1.touching);
    EXPECT_NEAR(r0.depth, r1.depth, 1e-9);
  }
  std::printf("[ConvexContact] warm start: %d support pairs cold, %d warm (30 hull pairs)\n", cold, warmIt);
  EXPECT_LT(warmIt, cold);
}

// A pair the collider keeps but that does not touch: the warm direction proves it with one
// support pair; separatedAlong says the same.
TEST(ConvexContact, FastExitAndSeparatedAlong) {
  BoxCore A(Vector3r(1, 0.5, 0.5)), B(Vector3r(0.5, 0.5, 1));
  const Matrix3r R = AngleAxisr(0.2, Vector3r::UnitZ()).matrix();
  WarmStart w;
  const Result touching = contact(placed(A, Vector3r::Zero(), 0.05, R), placed(B, Vector3r(1.55, 0.7, 0), 0.05), w);
  ASSERT_TRUE(touching.touching);
  const Result apart = contact(placed(A, Vector3r::Zero(), 0.05, R), placed(B, Vector3r(2.0, 0.7, 0), 0.05), w);
  EXPECT_FALSE(apart.touching);
  EXPECT_EQ(apart.iterations, 1);
  EXPECT_GT(apart.coreDistance, 0.1);

  int h1 = -1, h2 = -1;
  EXPECT_TRUE(separatedAlong(placed(A, Vector3r::Zero(), 0.05), placed(B, Vector3r(1.65, 0, 0), 0.05),
                             Vector3r(3, 0, 0), h1, h2));
  EXPECT_FALSE(separatedAlong(placed(A, Vector3r::Zero(), 0.05), placed(B, Vector3r(1.55, 0, 0), 0.05),
                              Vector3r(3, 0, 0), h1, h2));
  // a direction that does not separate, although the bodies are apart
  EXPECT_FALSE(separatedAlong(placed(A, Vector3r::Zero(), 0.05), placed(B, Vector3r(1.65, 0, 0), 0.05),
                              Vector3r(0, 1, 0), h1, h2));
}

// The GJK iteration cap is counted and the best bound so far is used (no dropped contact).
TEST(ConvexContact, IterationCapCounted) {
  std::mt19937_64 rng(11);
  HullCore A(randomHull(rng, 40, Vector3r(1, 1, 1))), B(randomHull(rng, 40, Vector3r(1, 1, 1)));
  const PlacedShape a = placed(A, Vector3r::Zero(), 0.5, randomRotation(rng));
  const PlacedShape b = placed(B, Vector3r(1.9, 0.1, 0.1), 0.5, randomRotation(rng));
  const Result ref = run(a, b);
  ASSERT_TRUE(ref.touching);
  Tolerances tol;
  tol.maxGjkIterations = 2;
  Counters c;
  WarmStart w;
  const Result r = contact(a, b, w, tol, &c);
  EXPECT_EQ(c.gjkIterationLimit.load(), 1);
  EXPECT_TRUE(r.touching);
  EXPECT_LE(r.depth, ref.depth + 1e-12);  // |v| is an upper bound of the distance
  EXPECT_TRUE(r.normal.allFinite());
}

TEST(ConvexContact, Deterministic) {
  std::mt19937_64 rng(3);
  HullCore A(randomHull(rng, 10, Vector3r(1, 0.6, 0.6))), B(randomHull(rng, 10, Vector3r(1, 1, 0.5)));
  const PlacedShape a = placed(A, Vector3r::Zero(), 0.05, randomRotation(rng));
  const PlacedShape b = placed(B, Vector3r(0.9, 0.2, 0.1), 0.05, randomRotation(rng));
  WarmStart w1, w2;
  const Result r1 = contact(a, b, w1), r2 = contact(a, b, w2);
  EXPECT_EQ(r1.depth, r2.depth);
  EXPECT_EQ(r1.normal, r2.normal);
  EXPECT_EQ(r1.point1, r2.point1);
  EXPECT_EQ(r1.point2, r2.point2);
  EXPECT_EQ(r1.iterations, r2.iterations);
  EXPECT_EQ(w1.direction, w2.direction);
  EXPECT_EQ(w1.hint1, w2.hint1);
  EXPECT_EQ(w1.hint2, w2.hint2);
}

// ---- random poses against brute force --------------------------------------------------

/// The Minkowski difference of two placed hulls as a point set (b - a).
std::vector<Vector3r> differencePoints(const HullCore& A, const PlacedShape& a, const HullCore& B,
                                       const PlacedShape& b) {
  std::vector<Vector3r> s;
  for (const Vector3r& q : B.v)
    for (const Vector3r& p : A.v) s.push_back((b.pos + b.R * q) - (a.pos + a.R * p));
  return s;
}

struct Facet {
  Vector3r n;  // outward unit normal
  Real offset;
};

/// The supporting planes through three points of s (all points on one side).
std::vector<Facet> facets(const std::vector<Vector3r>& s) {
  std::vector<Facet> out;
  const int n = static_cast<int>(s.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        Vector3r nn = (s[j] - s[i]).cross(s[k] - s[i]);
        const Real len = nn.norm();
        if (len < 1e-9) continue;
        nn /= len;
        const Real off = nn.dot(s[i]);
        bool below = true, above = true;
        for (int m = 0; m < n && (below || above); ++m) {
          const Real e = nn.dot(s[m]) - off;
          below = below && e <= 1e-12;
          above = above && e >= -1e-12;
        }
        if (below) out.push_back({nn, off});
        if (above) out.push_back({-nn, -off});
      }
  return out;
}

/// Distance from the origin to a point set's hull, the origin outside: the least over
/// vertices, segments and triangles (the closest point lies on one of them).
Real bruteDistance(const std::vector<Vector3r>& s) {
  const int n = static_cast<int>(s.size());
  Real best = 1e300;
  for (int i = 0; i < n; ++i) {
    best = std::min(best, s[i].norm());
    for (int j = i + 1; j < n; ++j) {
      const Vector3r t = s[j] - s[i];
      const Real l = -s[i].dot(t) / t.squaredNorm();
      if (l > 0 && l < 1) best = std::min(best, (s[i] + l * t).norm());
      for (int k = j + 1; k < n; ++k) {
        const Vector3r nn = (s[j] - s[i]).cross(s[k] - s[i]);
        const Real nn2 = nn.squaredNorm();
        if (nn2 < 1e-18) continue;
        const Vector3r p = nn * (s[i].dot(nn) / nn2);
        const Real c0 = (s[j] - p).cross(s[k] - p).dot(nn), c1 = (s[k] - p).cross(s[i] - p).dot(nn),
                   c2 = (s[i] - p).cross(s[j] - p).dot(nn);
        if (c0 > 0 && c1 > 0 && c2 > 0) best = std::min(best, p.norm());
      }
    }
  }
  return best;
}

/// Overlap of the cores along unit n (from body 1 to body 2), by brute-force supports.
Real overlapAlong(const HullCore& A, const PlacedShape& a, const HullCore& B, const PlacedShape& b, const Vector3r& n) {
  Real ha = -1e300, lb = 1e300;
  for (const Vector3r& p : A.v) ha = std::max(ha, n.dot(a.pos + a.R * p));
  for (const Vector3r& q : B.v) lb = std::min(lb, n.dot(b.pos + b.R * q));
  return ha - lb;
}

// A body moving past another (apart, touching through the margins, cores overlapping,
// apart again) with small turns each step: the warm-started answers (direction, hints and
// cached simplex carried along) equal the cold ones to the tolerances (1e-9 of the size)
// and realise their depth along their normal; warm starts cost fewer support pairs.
TEST(ConvexContact, WarmStartAlongATrajectory) {
  std::mt19937_64 rng(5);
  HullCore A(randomHull(rng, 10, Vector3r(1, 0.7, 0.5))), B(randomHull(rng, 10, Vector3r(0.6, 0.8, 0.5)));
  const Matrix3r Ra = randomRotation(rng);
  Matrix3r Rb = randomRotation(rng);
  const Matrix3r dR = AngleAxisr(0.01, Vector3r(1, 2, -1).normalized()).matrix();
  WarmStart w;
  int warmPairs = 0, coldPairs = 0, touchingSteps = 0, epaSteps = 0;
  for (int step = 0; step <= 300; ++step) {
    const Real t = step / 300.0;
    const Vector3r x(3 - 6 * t, 0.3 * std::sin(6 * t), 0.2);
    Rb = dR * Rb;
    const PlacedShape a = placed(A, Vector3r::Zero(), 0.05, Ra), b = placed(B, x, 0.05, Rb);
    const Result r = contact(a, b, w);
    WarmStart coldStart;
    const Result c = contact(a, b, coldStart);
    warmPairs += r.iterations;
    coldPairs += c.iterations;
    ASSERT_EQ(r.touching, c.touching) << step;
    if (!c.touching) continue;
    ++touchingSteps;
    if (c.usedEpa) ++epaSteps;
    EXPECT_NEAR(r.depth, c.depth, 2e-9) << step;
    // the core overlap along the normal is the depth less the margins (1e-9 + rounding)
    EXPECT_NEAR(overlapAlong(A, a, B, b, r.normal), r.depth - 0.1, 2e-9) << step;
  }
  std::printf("[ConvexContact] trajectory: %d touching steps (%d with EPA), support pairs %d warm, %d cold\n",
              touchingSteps, epaSteps, warmPairs, coldPairs);
  EXPECT_GT(touchingSteps, 20);
  EXPECT_GT(epaSteps, 5);
  EXPECT_LT(warmPairs, coldPairs);
}

// EPA's iteration cap is counted (not as a fallback) and answers with the least support
// overlap seen: a real overlap along its normal, so never below the penetration.
TEST(ConvexContact, EpaCapCounted) {
  std::mt19937_64 rng(13);
  HullCore A(randomHull(rng, 30, Vector3r(1, 1, 1))), B(randomHull(rng, 30, Vector3r(1, 1, 1)));
  const PlacedShape a = placed(A, Vector3r::Zero(), 0.05, randomRotation(rng));
  const PlacedShape b = placed(B, Vector3r(0.6, 0.1, 0.1), 0.05, randomRotation(rng));
  const Result ref = run(a, b);
  ASSERT_TRUE(ref.usedEpa);
  ASSERT_FALSE(ref.fallback);
  Tolerances tol;
  tol.maxEpaIterations = 2;
  Counters c;
  WarmStart w;
  const Result r = contact(a, b, w, tol, &c);
  EXPECT_EQ(c.epaIterationLimit.load(), 1);
  EXPECT_EQ(c.epaFallback.load(), 0);
  EXPECT_FALSE(r.fallback);
  ASSERT_TRUE(r.touching);
  EXPECT_GE(r.depth, ref.depth - 1e-12);
  EXPECT_NEAR(overlapAlong(A, a, B, b, r.normal), r.depth - 0.1, 1e-12);
}

// Random poses of random 7-vertex hulls, apart or overlapping. Margins larger than any gap
// make every pair touch, so that GJK reports exact distances. Tolerances: GJK and EPA stop
// when their bounds are within 1e-9 * size (size 1 here), so the distance and the
// penetration must match brute force to 1e-9 (+ rounding); the normal must realise them.
TEST(ConvexContact, RandomHullsAgainstBruteForce) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<Real> dist(0.2, 1.8);
  int apart = 0, overlapping = 0, fallbacks = 0;
  Counters c;
  for (int k = 0; k < 60; ++k) {
    HullCore A(randomHull(rng, 7, Vector3r(1, 0.8, 0.6))), B(randomHull(rng, 7, Vector3r(0.9, 0.9, 0.5)));
    const PlacedShape a = placed(A, Vector3r(0.1, -0.2, 0.3), 1.0, randomRotation(rng));
    const PlacedShape b = placed(B, a.pos + dist(rng) * randomUnit(rng), 1.0, randomRotation(rng));
    const std::vector<Vector3r> s = differencePoints(A, a, B, b);
    const std::vector<Facet> fs = facets(s);
    ASSERT_GE(fs.size(), 4u);
    bool inside = true;
    Real pen = 1e300;
    Vector3r penDir = Vector3r::Zero();
    for (const Facet& f : fs) {
      inside = inside && f.offset > 0;
      if (f.offset < pen) {
        pen = f.offset;
        penDir = -f.n;
      }
    }
    WarmStart w;
    const Result r = contact(a, b, w, Tolerances{}, &c);
    ASSERT_TRUE(r.touching) << k;
    ASSERT_TRUE(r.normal.allFinite() && r.point1.allFinite() && r.point2.allFinite()) << k;
    EXPECT_NEAR(r.normal.norm(), 1, 1e-12);
    EXPECT_NEAR(r.depth, a.margin + b.margin - r.coreDistance, 1e-12);
    const Vector3r core1 = r.point1 - a.margin * r.normal, core2 = r.point2 + b.margin * r.normal;
    if (r.fallback) ++fallbacks;
    if (!inside) {
      ++apart;
      const Real d = bruteDistance(s);
      EXPECT_FALSE(r.usedEpa) << k;
      EXPECT_NEAR(r.coreDistance, d, 1.1e-9) << k;
      EXPECT_NEAR(-overlapAlong(A, a, B, b, r.normal), d, 1.1e-9) << k;  // the normal separates by d
      EXPECT_NEAR((core2 - core1).norm(), d, 1e-9) << k;
      EXPECT_LT((core2 - core1 - r.coreDistance * r.normal).norm(), 1e-6) << k;
    } else {
      ++overlapping;
      EXPECT_TRUE(r.usedEpa) << k;
      EXPECT_NEAR(-r.coreDistance, pen, 1.1e-9) << k << " brute normal " << penDir.transpose();
      EXPECT_NEAR(overlapAlong(A, a, B, b, r.normal), pen, 1.1e-9) << k;  // the normal realises it
      EXPECT_LT((core1 - core2 - pen * r.normal).norm(), 1e-6) << k;
    }
  }
  std::printf("[ConvexContact] brute force: %d apart, %d overlapping, %d fallbacks, epa %lld\n", apart, overlapping,
              fallbacks, static_cast<long long>(c.epa.load()));
  EXPECT_GT(apart, 10);
  EXPECT_GT(overlapping, 10);
  EXPECT_EQ(c.epa.load(), overlapping);
}

// EPA against sampled upper bounds: the support overlap along any direction bounds the
// penetration from above; EPA must not exceed the least one over 2000 random directions and
// 2000 directions within 0.05 rad of its normal, and must come within 5e-3 of it (the
// sampling's resolution: the nearest sample lies some 1e-3 rad from the optimum).
TEST(ConvexContact, EpaBelowSampledUpperBound) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<Real> cone(0, 0.05);
  for (int k = 0; k < 10; ++k) {
    HullCore A(randomHull(rng, 16, Vector3r(1, 0.7, 0.5))), B(randomHull(rng, 16, Vector3r(0.6, 0.9, 0.7)));
    const PlacedShape a = placed(A, Vector3r::Zero(), 0.01, randomRotation(rng));
    const PlacedShape b = placed(B, 0.5 * randomUnit(rng), 0.01, randomRotation(rng));
    const Result r = run(a, b);
    ASSERT_TRUE(r.usedEpa) << k;
    Real upper = 1e300;
    for (int i = 0; i < 2000; ++i) upper = std::min(upper, overlapAlong(A, a, B, b, randomUnit(rng)));
    for (int i = 0; i < 2000; ++i) {
      const Vector3r t = randomUnit(rng).cross(r.normal).normalized();
      upper = std::min(upper, overlapAlong(A, a, B, b, AngleAxisr(cone(rng), t) * r.normal));
    }
    const Real pen = -r.coreDistance;
    EXPECT_LE(pen, upper + 1e-12) << k;
    EXPECT_GT(pen, upper - 5e-3) << k;
  }
}

// ---- timing (printed, not asserted) -----------------------------------------------------

double threadCpuNs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e9 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec);
}

/// Wall and thread-CPU nanoseconds per call (the CPU figure leaves out time the thread
/// waited for a core on a loaded machine).
template <class F>
std::pair<double, double> nsPerCall(int n, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = threadCpuNs();
  for (int i = 0; i < n; ++i) f(i);
  const double c1 = threadCpuNs();
  const auto t1 = std::chrono::steady_clock::now();
  return {std::chrono::duration<double, std::nano>(t1 - t0).count() / n, (c1 - c0) / n};
}

// Tolerances::simplexFirst on a face resting on a face while the upper box turns (1e-4 rad a
// call about the vertical, a slow wobble about x): the same contact as the search started
// along the warm direction, within twice the search's tolerance (each answer is within
// Tolerances::relative x size of the distance; normals within 1e-8 rad, as the wobble tilts the
// faces and the closest points move within the tolerance), with
// fewer support pairs: the moved simplex spans the same face of D, so one pair confirms it.
TEST(ConvexContact, SimplexFirstAgreesOnTurningFaceContact) {
  BoxCore A(Vector3r(0.5, 0.4, 0.3)), B(Vector3r(0.3, 0.5, 0.4));
  const Real size = 0.7, tolAbs = Tolerances{}.relative * size;
  const PlacedShape a = placed(A, Vector3r::Zero(), 0.05, Matrix3r::Identity(), size);
  Tolerances first;
  first.simplexFirst = true;
  WarmStart wOld, wNew;
  int pairsOld = 0, pairsNew = 0;
  Real worstDist = 0, worstAngle = 0;
  const int steps = 400;
  for (int k = 0; k < steps; ++k) {
    const Matrix3r R =
        (AngleAxisr(1e-4 * k, Vector3r::UnitZ()) * AngleAxisr(1e-5 * std::sin(0.05 * k), Vector3r::UnitX()))
            .toRotationMatrix();
    const PlacedShape b = placed(B, Vector3r(0.1, -0.05, 0.3 + 0.4 + 0.05), 0.05, R, size);
    const Result o = contact(a, b, wOld);
    const Result n = contact(a, b, wNew, first);
    ASSERT_TRUE(o.touching);
    ASSERT_TRUE(n.touching);
    pairsOld += o.iterations;
    pairsNew += n.iterations;
    worstDist = std::max(worstDist, std::abs(o.coreDistance - n.coreDistance));
    worstAngle = std::max(worstAngle, o.normal.cross(n.normal).norm());  // acos is blind below ~1e-8
  }
  std::printf(
      "[ConvexContact] turning face contact, %d calls: support pairs %d (warm direction) / %d (simplex first); "
      "worst distance difference %.3g, normal %.3g rad\n",
      steps, pairsOld, pairsNew, worstDist, worstAngle);
  // The cost of each (printed, not asserted): the same turning sequence again, timed.
  const auto timed = [&](const Tolerances& tol) {
    WarmStart w;
    volatile Real sink = 0;
    return nsPerCall(steps,
                     [&](int k) {
                       const Matrix3r R = (AngleAxisr(1e-4 * k, Vector3r::UnitZ()) *
                                           AngleAxisr(1e-5 * std::sin(0.05 * k), Vector3r::UnitX()))
                                              .toRotationMatrix();
                       sink = sink + contact(a, placed(B, Vector3r(0.1, -0.05, 0.75), 0.05, R, size), w, tol).depth;
                     })
        .second;
  };
  const double nsOld = timed(Tolerances{}), nsNew = timed(first);
  std::printf("[ConvexContact] turning face contact: %.1f ns/call cpu (warm direction), %.1f (simplex first)\n", nsOld,
              nsNew);
  EXPECT_LE(worstDist, 2 * tolAbs);
  EXPECT_LE(worstAngle, 1e-8);  // measured 4.5e-9: the wobble tilts the faces, the closest points move within tol
  EXPECT_LT(pairsNew, pairsOld);
}

TEST(ConvexContact, TimingCuboids) {
  BoxCore A(Vector3r(0.5, 0.4, 0.3)), B(Vector3r(0.3, 0.5, 0.4));
  const Matrix3r Ra = AngleAxisr(0.3, Vector3r(1, 2, 3).normalized()).matrix();
  const Matrix3r Rb = AngleAxisr(-0.5, Vector3r(3, -1, 2).normalized()).matrix();
  const PlacedShape a = placed(A, Vector3r::Zero(), 0.05, Ra, 0.7);
  // B along x where the cores are 0.05 apart (touching through the margins' 0.1), found by
  // bisection on exact distances (margins larger than the gap); closer: the cores overlap
  const auto distanceAt = [&](Real x) {
    WarmStart w;
    return contact(placed(A, Vector3r::Zero(), 1, Ra, 0.7), placed(B, Vector3r(x, 0, 0), 1, Rb, 0.7), w).coreDistance;
  };
  Real lo = 0.5, hi = 2;
  for (int i = 0; i < 60; ++i) (distanceAt((lo + hi) / 2) < 0.05 ? lo : hi) = (lo + hi) / 2;
  const PlacedShape touching = placed(B, Vector3r(lo, 0, 0), 0.05, Rb, 0.7);
  const PlacedShape overlapping = placed(B, Vector3r(lo - 0.15, 0, 0), 0.05, Rb, 0.7);
  const PlacedShape apart = placed(B, Vector3r(lo + 0.3, 0, 0), 0.05, Rb, 0.7);
  const int n = 5000;
  volatile Real sink = 0;
  Result last;
  auto measure = [&](const PlacedShape& b, bool warmStart, const char* what) {
    WarmStart w;
    last = contact(a, b, w);
    const auto [wall, cpu] = nsPerCall(n, [&](int) {
      if (!warmStart) w = WarmStart{};
      last = contact(a, b, w);
      sink = sink + last.depth;
    });
    std::printf("[ConvexContact] cuboids %-20s %s: %7.1f ns/call cpu (%7.1f wall), %d support pairs, depth %.6g\n",
                what, warmStart ? "warm" : "cold", cpu, wall, last.iterations, last.depth);
  };
  measure(touching, true, "touching via margins");
  EXPECT_TRUE(last.touching);
  EXPECT_FALSE(last.usedEpa);
  measure(touching, false, "touching via margins");
  measure(overlapping, true, "cores overlapping");
  EXPECT_TRUE(last.usedEpa);
  measure(overlapping, false, "cores overlapping");
  measure(apart, true, "apart");
  EXPECT_FALSE(last.touching);
  measure(apart, false, "apart");
}

}  // namespace
}  // namespace sudodem::convex

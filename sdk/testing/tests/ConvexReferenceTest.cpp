// SPDX-License-Identifier: GPL-3.0-or-later
// The CGAL reference checker against closed forms. Tolerances: the checker is exact up to
// the final rounding to double (a few ulps of the coordinates, ~1e-15 here); the mass
// properties are summed in double over a few dozen tetrahedra (~1e-14 relative).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "sudodem/testing/ConvexReference.hpp"

namespace sudodem::testing {
namespace {

constexpr Real kExact = 1e-14;

PointSet box(const Vector3r& lo, const Vector3r& hi) {
  PointSet p;
  for (int i = 0; i < 8; ++i) p.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  return p;
}

PointSet centredBox(const Vector3r& half) { return box(-half, half); }

Matrix3r rotation(Real angle, const Vector3r& axis) { return AngleAxisr(angle, axis.normalized()).toRotationMatrix(); }

// Inside a convex hull given by its vertices, tested by the linear program's certificate
// we already trust elsewhere: a point is in the hull iff its distance to it is zero.
bool inHull(const Vector3r& x, const PointSet& hull) { return distance(PointSet{x}, hull).squaredDistance <= 1e-28; }

// The distance certificate: along the direction the gap between the support values of
// the two hulls equals the distance (no direction separates them by more).
Real gapAlong(const Vector3r& d, const PointSet& A, const PointSet& B) {
  Real hA = -1e300, lowB = 1e300;
  for (const auto& a : A) hA = std::max(hA, d.dot(a));
  for (const auto& b : B) lowB = std::min(lowB, d.dot(b));
  return lowB - hA;
}

const Arithmetic kBoth[] = {Arithmetic::Exact, Arithmetic::Double};
const char* name(Arithmetic a) { return a == Arithmetic::Exact ? "exact" : "double"; }

void expectMatrixNear(const Matrix3r& a, const Matrix3r& b, Real tol) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(a(i, j), b(i, j), tol) << "entry (" << i << "," << j << ")";
}

TEST(MassProperties, UnitCubeWithInteriorAndFacePoints) {
  PointSet pts = box(Vector3r::Zero(), Vector3r::Ones());
  // Points that are not vertices must not change anything.
  pts.emplace_back(0.5, 0.5, 0.5);
  pts.emplace_back(0.5, 0.5, 1.0);
  pts.emplace_back(0.2, 0.0, 0.7);
  const auto m = massProperties(pts);
  EXPECT_NEAR(m.volume, 1.0, kExact);
  EXPECT_LT((m.centroid - Vector3r::Constant(0.5)).norm(), kExact);
  // Cube of side a, mass a^3: I = a^5 / 6 about every central axis, no products.
  expectMatrixNear(m.inertia, Matrix3r::Identity() / 6, kExact);
  EXPECT_EQ(m.vertices, 8);
}

TEST(MassProperties, CornerTetrahedron) {
  const PointSet pts{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const auto m = massProperties(pts);
  EXPECT_NEAR(m.volume, 1.0 / 6, kExact);
  EXPECT_LT((m.centroid - Vector3r::Constant(0.25)).norm(), kExact);
  // Right tetrahedron with unit legs, mass m = 1/6, about its centroid (Tonon 2004; also
  // standard tables): I_xx = 3 m (1 + 1) / 80 = 1/80, I_xy = +m / 80 = 1/480 (product
  // int x y dV central = -1/480, entered with the minus sign).
  Matrix3r expected;
  expected << 1.0 / 80, 1.0 / 480, 1.0 / 480, 1.0 / 480, 1.0 / 80, 1.0 / 480, 1.0 / 480, 1.0 / 480, 1.0 / 80;
  expectMatrixNear(m.inertia, expected, kExact);
}

TEST(MassProperties, OffCentreRotatedBox) {
  const Vector3r half(0.5, 1.0, 1.5), pos(3.0, -2.0, 7.5);
  const Matrix3r R = rotation(0.7, Vector3r(1, 2, -0.5));
  const auto m = massProperties(transformed(centredBox(half), R, pos));
  const Real V = 8 * half.prod();
  EXPECT_NEAR(m.volume, V, kExact * V);
  EXPECT_LT((m.centroid - pos).norm(), kExact * 10);
  // Box of sides a, b, c: I = m / 12 diag(b^2 + c^2, ...), turned into the scene by R.
  const Vector3r s = 2 * half;
  const Vector3r d(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(), s.x() * s.x() + s.y() * s.y());
  const Matrix3r expected = R * (V / 12 * d).asDiagonal() * R.transpose();
  expectMatrixNear(m.inertia, expected, kExact * 100);
}

TEST(MassProperties, RefusesFlatSets) {
  const PointSet flat{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.3, 0.2, 0}};
  EXPECT_THROW(massProperties(flat), std::invalid_argument);
  EXPECT_THROW(massProperties(PointSet{{0, 0, 0}, {1, 1, 1}}), std::invalid_argument);
}

TEST(Distance, AxisAlignedBoxes) {
  const PointSet A = box(Vector3r::Zero(), Vector3r::Ones());
  const PointSet B = box(Vector3r(3, 0.5, 2), Vector3r(4, 1.5, 3));
  const auto r = distance(A, B);
  // Gaps 2 in x and 1 in z, the y ranges overlap.
  EXPECT_TRUE(r.separated);
  EXPECT_NEAR(r.distance, std::sqrt(5.0), kExact);
  EXPECT_NEAR(r.squaredDistance, 5.0, kExact);
  EXPECT_LT((r.direction - Vector3r(2, 0, 1) / std::sqrt(5.0)).norm(), kExact);
  EXPECT_NEAR((r.pointB - r.pointA).norm(), r.distance, kExact);
  EXPECT_TRUE(inHull(r.pointA, A));
  EXPECT_TRUE(inHull(r.pointB, B));
  EXPECT_NEAR(r.pointA.x(), 1.0, kExact);
  EXPECT_NEAR(r.pointA.z(), 1.0, kExact);
  EXPECT_NEAR(r.pointB.x(), 3.0, kExact);
  EXPECT_NEAR(r.pointB.z(), 2.0, kExact);
}

TEST(Distance, BoxAndTetrahedronVertexToEdge) {
  const PointSet A = centredBox(Vector3r::Ones());
  // The apex q lies beyond the box's edge x = 1, y = 1 (z = 0.5 inside the range); the
  // other vertices go away from the box along (2, 1, 0) and sideways, so q is the nearest
  // point: the box's nearest point is (1, 1, 0.5), distance sqrt(2^2 + 1^2).
  const Vector3r q(3, 2, 0.5);
  const PointSet B{q, q + Vector3r(2, 1, 1), q + Vector3r(2, 1, -1), q + Vector3r(1.5, 2, 0)};
  const auto r = distance(A, B);
  EXPECT_TRUE(r.separated);
  EXPECT_NEAR(r.distance, std::sqrt(5.0), kExact);
  EXPECT_LT((r.pointA - Vector3r(1, 1, 0.5)).norm(), kExact);
  EXPECT_LT((r.pointB - q).norm(), kExact);
  EXPECT_NEAR(gapAlong(r.direction, A, B), r.distance, kExact);
  // Body order: the same distance, the direction reversed.
  const auto s = distance(B, A);
  EXPECT_NEAR(s.distance, r.distance, kExact);
  EXPECT_LT((s.direction + r.direction).norm(), kExact);
}

TEST(Distance, RotatedCubeEdgeToFace) {
  const PointSet A = centredBox(Vector3r::Ones());
  // A cube turned 45 degrees about z presents a vertical edge at x = c - sqrt(2).
  const Real c = 4;
  const PointSet B =
      transformed(centredBox(Vector3r::Ones()), rotation(M_PI / 4, Vector3r::UnitZ()), Vector3r(c, 0, 0));
  const auto r = distance(A, B);
  EXPECT_NEAR(r.distance, c - std::sqrt(2.0) - 1, kExact);
  EXPECT_LT((r.direction - Vector3r::UnitX()).norm(), kExact);
  EXPECT_NEAR(gapAlong(r.direction, A, B), r.distance, kExact);
  EXPECT_TRUE(inHull(r.pointA, A));
  EXPECT_TRUE(inHull(r.pointB, B));
}

TEST(Distance, OverlappingHullsHaveZeroDistance) {
  const auto r = distance(centredBox(Vector3r::Ones()), box(Vector3r(0.5, 0.5, 0.5), Vector3r(2, 2, 2)));
  EXPECT_FALSE(r.separated);
  EXPECT_EQ(r.distance, 0.0);
  EXPECT_EQ(r.direction, Vector3r::Zero());
}

TEST(Penetration, OverlappingBoxesSmallestOverlapAxis) {
  for (const Arithmetic ar : kBoth) {
    SCOPED_TRACE(name(ar));
    const PointSet A = centredBox(Vector3r::Ones());
    const PointSet B = transformed(centredBox(Vector3r(0.5, 2, 1.5)), Matrix3r::Identity(), Vector3r(1.2, 0.3, -0.2));
    // B spans x in [0.7, 1.7], y in [-1.7, 2.3], z in [-1.7, 1.3]. Moving B to separate it
    // costs 1 - 0.7 = 0.3 along +x, 2.7 along -x, 2.7 / 3.3 along +-y, 2.7 / 2.3 along +-z:
    // the difference of two axis-aligned boxes is a box, its nearest face is at 0.3 (+x).
    const auto r = penetration(A, B, ar);
    EXPECT_TRUE(r.overlapping);
    EXPECT_NEAR(r.depth, 0.3, kExact);
    EXPECT_LT((r.normal - Vector3r::UnitX()).norm(), kExact);
    EXPECT_EQ(r.nearestPlanes, 1);
    const auto s = penetration(B, A, ar);
    EXPECT_NEAR(s.depth, 0.3, kExact);
    EXPECT_LT((s.normal + Vector3r::UnitX()).norm(), kExact);
    // Moving B by depth along the normal leaves it touching A (distance zero, just).
    const auto moved = transformed(B, Matrix3r::Identity(), r.depth * r.normal);
    EXPECT_LT(distance(A, moved).distance, kExact);
    EXPECT_FALSE(penetration(A, transformed(B, Matrix3r::Identity(), 1.01 * r.depth * r.normal), ar).overlapping);
  }
}

TEST(Penetration, RotatedBoxCornerIntoFace) {
  for (const Arithmetic ar : kBoth) {
    SCOPED_TRACE(name(ar));
    const PointSet A = centredBox(Vector3r(2, 2, 1));
    // A unit cube standing on a corner (its diagonal along z), pushed 0.1 into A's top face:
    // the deepest point is the lower corner at z = 1 - 0.1; every other direction needs more.
    const Matrix3r R = rotation(std::acos(1 / std::sqrt(3.0)), Vector3r(1, -1, 0));
    const Real halfDiagonal = std::sqrt(3.0) / 2;
    const PointSet B = transformed(centredBox(Vector3r::Constant(0.5)), R, Vector3r(0.1, -0.2, 1 - 0.1 + halfDiagonal));
    const auto r = penetration(A, B, ar);
    EXPECT_TRUE(r.overlapping);
    EXPECT_NEAR(r.depth, 0.1, 1e-13);
    EXPECT_LT((r.normal - Vector3r::UnitZ()).norm(), 1e-13);
  }
}

TEST(Penetration, PointInsideTetrahedron) {
  for (const Arithmetic ar : kBoth) {
    SCOPED_TRACE(name(ar));
    // A - B is then a tetrahedron (the hull of four points, which CGAL 5.5 gave inwards).
    const PointSet A{{0.1, 0.2, 0.3}};
    const PointSet B{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    // Distances to the faces x = 0, y = 0, z = 0, x + y + z = 1: 0.1, 0.2, 0.3, 0.4 / sqrt(3).
    // B must move by 0.1 along +x for its face x = 0 to pass the point.
    const auto r = penetration(A, B, ar);
    EXPECT_TRUE(r.overlapping);
    EXPECT_NEAR(r.depth, 0.1, kExact);
    EXPECT_LT((r.normal - Vector3r::UnitX()).norm(), kExact);
    if (ar == Arithmetic::Exact) {
      EXPECT_EQ(r.facets, 4);
    }
  }
}

TEST(Penetration, TiesAndSeparatedHulls) {
  for (const Arithmetic ar : kBoth) {
    SCOPED_TRACE(name(ar));
    const PointSet A = centredBox(Vector3r::Ones());
    // Overlaps of 0.5 in x and y alike: two nearest planes.
    const auto tie = penetration(A, transformed(A, Matrix3r::Identity(), Vector3r(1.5, 1.5, 0)), ar);
    EXPECT_TRUE(tie.overlapping);
    EXPECT_NEAR(tie.depth, 0.5, kExact);
    EXPECT_EQ(tie.nearestPlanes, 2);
    // Apart by 0.5 along x: the depth is minus the gap along the facet normal.
    const auto apart = penetration(A, transformed(A, Matrix3r::Identity(), Vector3r(2.5, 0.3, 0)), ar);
    EXPECT_FALSE(apart.overlapping);
    EXPECT_NEAR(apart.depth, -0.5, kExact);
    EXPECT_LT((apart.normal - Vector3r::UnitX()).norm(), kExact);
    // Apart diagonally (gaps 2 and 1): the facet bound -2 is no more than the distance sqrt(5).
    const auto diag = penetration(A, transformed(A, Matrix3r::Identity(), Vector3r(4, 0, 3)), ar);
    EXPECT_FALSE(diag.overlapping);
    // (The small Double sets score more directions than facet normals: between the two.)
    if (ar == Arithmetic::Exact) {
      EXPECT_NEAR(diag.depth, -2.0, kExact);
    } else {
      EXPECT_LE(diag.depth, -2.0 + kExact);
    }
    EXPECT_LE(-diag.depth, distance(A, transformed(A, Matrix3r::Identity(), Vector3r(4, 0, 3))).distance);
  }
}

TEST(Penetration, DoubleAgreesWithExactOnRandomPolytopes) {
  // Random polytopes near the unit ball, overlapping by various amounts: 12 points each
  // (the Double variant's candidate path) and 14 (its hull path). Its only errors are
  // roundings of coordinates of size ~2: 1e-13 holds.
  std::uint32_t state = 12345;
  auto uniform = [&state] {
    state = state * 1664525u + 1013904223u;
    return static_cast<Real>(state >> 8) / static_cast<Real>(1u << 24) * 2 - 1;
  };
  auto polytope = [&](const Vector3r& c, int n) {
    PointSet p;
    for (int i = 0; i < n; ++i) p.push_back(c + Vector3r(uniform(), uniform(), uniform()));
    return p;
  };
  for (int k = 0; k < 24; ++k) {
    const int n = k % 2 == 0 ? 12 : 14;
    const PointSet A = polytope(Vector3r::Zero(), n);
    const PointSet B = polytope(Vector3r(0.1 * k, 0.3 * uniform(), 0.3 * uniform()), n);
    const auto e = penetration(A, B, Arithmetic::Exact);
    const auto d = penetration(A, B, Arithmetic::Double);
    EXPECT_EQ(e.overlapping, d.overlapping) << k;
    if (e.overlapping) {
      EXPECT_NEAR(e.depth, d.depth, 1e-13) << k;
      EXPECT_LT((e.normal - d.normal).norm(), 1e-12) << k;
    } else {
      // Apart, both are minus lower bounds of the distance; the candidates' at least as good.
      const Real dist = distance(A, B).distance;
      EXPECT_LE(-e.depth, dist + 1e-14) << k;
      EXPECT_LE(-d.depth, dist + 1e-14) << k;
      EXPECT_GE(-d.depth, -e.depth - 1e-13) << k;
    }
  }
}

TEST(Sampling, FibonacciDirectionsAreUnitAndSpread) {
  const auto d = fibonacciDirections(500);
  ASSERT_EQ(d.size(), 500u);
  Vector3r sum = Vector3r::Zero();
  for (const auto& v : d) {
    EXPECT_NEAR(v.norm(), 1.0, kExact);
    sum += v;
  }
  // A balanced lattice: the mean direction nearly vanishes.
  EXPECT_LT(sum.norm() / 500, 1e-2);
}

TEST(Sampling, SpheresWithinTheStatedBounds) {
  const Real radius = 0.7;
  const SupportFunction sphere = [radius](const Vector3r& n) { return Vector3r(radius * n); };
  const auto samples = hullOfSamples(sphere, 200);
  const Real eps = samplingTolerance(sphere, samples);
  // A sphere sampled at N points: the spherical caps between samples have angular radius
  // about sqrt(4 / N), so the gap is r (1 - cos) ~ 2 r / N = 0.007; the check set finds it.
  EXPECT_GT(eps, 0.0);
  EXPECT_LT(eps, 4 * radius / 200);
  // Two spheres with centres 2 apart: the true distance 2 - 2 r and the sampled one.
  const Vector3r c(2, 0, 0);
  const auto far = distance(samples, transformed(samples, Matrix3r::Identity(), c));
  EXPECT_GE(far.distance, 2 - 2 * radius - kExact);
  EXPECT_LE(far.distance, 2 - 2 * radius + 2 * eps);
  // Centres 1 apart: true depth 2 r - 1; the sampled hulls are inside, so shallower.
  const auto pen = penetration(samples, transformed(samples, Matrix3r::Identity(), Vector3r(1, 0, 0)));
  EXPECT_TRUE(pen.overlapping);
  EXPECT_LE(pen.depth, 2 * radius - 1 + kExact);
  EXPECT_GE(pen.depth, 2 * radius - 1 - 2 * eps);
  EXPECT_GT(pen.normal.x(), 0.99);
  // The sampled volume is below the ball's and within the shell the tolerance allows.
  const Real ball = 4.0 / 3 * M_PI * std::pow(radius, 3);
  const Real inner = 4.0 / 3 * M_PI * std::pow(radius - eps, 3);
  const auto m = massProperties(samples);
  EXPECT_LT(m.volume, ball);
  EXPECT_GT(m.volume, inner);
}

TEST(Inputs, EmptySetsAreRefused) {
  EXPECT_THROW(distance(PointSet{}, PointSet{{0, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(penetration(PointSet{{0, 0, 0}}, PointSet{}), std::invalid_argument);
  EXPECT_THROW(fibonacciDirections(0), std::invalid_argument);
}

}  // namespace
}  // namespace sudodem::testing

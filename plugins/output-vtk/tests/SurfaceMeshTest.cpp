// SPDX-License-Identifier: GPL-3.0-or-later
// The SDK's tessellation from the support mapping (sudodem/SurfaceMesh.hpp): vertices on the
// surface, closed and outward meshes, the stated tolerance, polytopes as their hull, flat
// shapes as their outline.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "Superquadrics.hpp"
#include "sudodem/Registrar.hpp"
#include "sudodem/SphereShape.hpp"
#include "sudodem/SurfaceMesh.hpp"

using namespace sudodem;

namespace {

/// A box of half sizes e: a polytope whose support gives its 8 corners.
class Box final : public ConvexShape {
 public:
  explicit Box(Vector3r e) : e_(e) {}
  Real volume() const override { return 8 * e_.prod(); }
  MassProperties massProperties(Real) const override { return {}; }
  Real boundingRadius() const override { return e_.norm(); }
  Real inscribedRadius() const override { return e_.minCoeff(); }
  Vector3r supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const override {
    const Vector3r p(n.x() >= 0 ? e_.x() : -e_.x(), n.y() >= 0 ? e_.y() : -e_.y(), n.z() >= 0 ? e_.z() : -e_.z());
    h = n.dot(p);
    if (J != nullptr) J->setZero();
    return p;
  }
  Real insideFunction(const Vector3r& x) const override { return x.cwiseAbs().cwiseQuotient(e_).maxCoeff(); }

 private:
  Vector3r e_;
};

/// An ellipse of semi-axes a, b in the x-y plane (what a 2D shape's support looks like).
class FlatEllipse final : public ConvexShape {
 public:
  FlatEllipse(Real a, Real b) : a_(a), b_(b) {}
  Real volume() const override { return std::numbers::pi * a_ * b_; }
  MassProperties massProperties(Real) const override { return {}; }
  Real boundingRadius() const override { return std::max(a_, b_); }
  Real inscribedRadius() const override { return std::min(a_, b_); }
  Vector3r supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const override {
    const Real s = std::hypot(a_ * n.x(), b_ * n.y());
    const Vector3r p = s > 0 ? Vector3r(a_ * a_ * n.x() / s, b_ * b_ * n.y() / s, 0) : Vector3r(a_, 0, 0);
    h = n.dot(p);
    if (J != nullptr) J->setZero();
    return p;
  }
  Real insideFunction(const Vector3r& x) const override { return std::pow(x.x() / a_, 2) + std::pow(x.y() / b_, 2); }

 private:
  Real a_, b_;
};

/// Every edge is used once in each direction (a closed, consistently oriented surface).
bool closedAndOriented(const SurfaceMesh& m) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [e, count] : edges) {
    if (count != 1) return false;
    const auto back = edges.find({e.second, e.first});
    if (back == edges.end() || back->second != 1) return false;
  }
  return !edges.empty();
}

/// The enclosed volume (divergence theorem): positive for outward triangles.
Real enclosedVolume(const SurfaceMesh& m) {
  Real v = 0;
  for (const auto& t : m.triangles) {
    v += m.vertices[static_cast<std::size_t>(t[0])].dot(
             m.vertices[static_cast<std::size_t>(t[1])].cross(m.vertices[static_cast<std::size_t>(t[2])])) /
         6;
  }
  return v;
}

}  // namespace

// The icosphere's sag: 1 - cos of its triangles' angular circumradius, which shrinks as 1/k^2.
TEST(SurfaceMesh, RelativeToleranceShrinksAsTheSquareOfTheResolution) {
  for (int k : {1, 2, 4, 6, 8, 16}) {
    const Real t = SurfaceMesh::relativeTolerance(k);
    EXPECT_GT(t, 0.2 / (k * k)) << k;
    EXPECT_LT(t, 0.3 / (k * k)) << k;
  }
}

// A sphere: the vertices on it to rounding, every triangle's plane within the stated
// tolerance of the radius (its circumcentre is the farthest point), closed and outward.
TEST(SurfaceMesh, SphereIsWithinTheStatedTolerance) {
  SphereShape s;
  s.radius = 2;
  for (int k : {1, 3, 6}) {
    const SurfaceMesh m = s.surfaceMesh(k);
    EXPECT_EQ(m.vertices.size(), static_cast<std::size_t>(10 * k * k + 2)) << k;
    EXPECT_EQ(m.triangles.size(), static_cast<std::size_t>(20 * k * k)) << k;
    for (const auto& v : m.vertices) EXPECT_NEAR(v.norm(), 2, 1e-12);
    const Real tol = SurfaceMesh::relativeTolerance(k);
    Real worst = 0;
    for (const auto& t : m.triangles) {
      const Vector3r& a = m.vertices[static_cast<std::size_t>(t[0])];
      const Vector3r n =
          (m.vertices[static_cast<std::size_t>(t[1])] - a).cross(m.vertices[static_cast<std::size_t>(t[2])] - a);
      ASSERT_GT(n.dot(a), 0);  // outward
      worst = std::max(worst, 1 - n.normalized().dot(a) / 2);
    }
    EXPECT_LE(worst, tol + 1e-12) << k;
    EXPECT_GT(worst, 0.9 * tol) << k;  // the bound is reached, not loose
    EXPECT_TRUE(closedAndOriented(m)) << k;
    EXPECT_NEAR(enclosedVolume(m), s.volume(), 3 * tol * s.volume()) << k;
  }
}

/// The largest radial gap between the mesh and a superellipsoid's surface, over the
/// triangles' centroids and edge midpoints: 1 - F^(eps2/2), since F(s x) = s^(2/eps2) F(x).
/// Fails if a vertex is off the surface or a point of a triangle outside the shape.
Real radialGap(const Superquadrics& sq, const SurfaceMesh& m) {
  for (const auto& v : m.vertices) EXPECT_NEAR(sq.insideFunction(v), 1, 1e-9);
  Real worst = 0;
  for (const auto& t : m.triangles) {
    for (const Vector3r& w :
         {Vector3r(Vector3r(1, 1, 1) / 3), Vector3r(0.5, 0.5, 0), Vector3r(0, 0.5, 0.5), Vector3r(0.5, 0, 0.5)}) {
      const Vector3r p = w[0] * m.vertices[static_cast<std::size_t>(t[0])] +
                         w[1] * m.vertices[static_cast<std::size_t>(t[1])] +
                         w[2] * m.vertices[static_cast<std::size_t>(t[2])];
      const Real F = sq.insideFunction(p);
      EXPECT_LE(F, 1 + 1e-9);  // convexity: inside
      worst = std::max(worst, 1 - std::pow(F, sq.eps2 / 2));
    }
  }
  return worst;
}

// Superellipsoids: vertices on F = 1, the triangles inside, closed and outward, and the
// radial gap sudodem/SurfaceMesh.hpp and docs/visualisation.md state: at the default
// resolution 6, within 1 % for an ellipsoid, 3 % for shapes of example 1's range (aspect
// ratios to 2.5, eps 0.7 .. 1.6) and 4 % for a blocky (eps1 0.5) and pointed (eps2 1.4)
// one; less than half that at twice the resolution; the volume within 2 %.
TEST(SurfaceMesh, SuperellipsoidVerticesOnTheSurfaceTrianglesWithinTolerance) {
  struct Case {
    Real ry, rz, eps1, eps2, bound;
  };
  for (const Case& c : {Case{0.4, 0.9, 0.7, 1.6, 0.03}, Case{0.9, 0.4, 1.6, 0.7, 0.03}, Case{0.6, 0.6, 1.0, 1.0, 0.01},
                        Case{0.6, 0.4, 0.5, 1.4, 0.04}}) {
    const auto sq = sudodem::make<Superquadrics>(nlohmann::json{
        {"rx", 1.0}, {"ry", c.ry}, {"rz", c.rz}, {"eps1", c.eps1}, {"eps2", c.eps2}, {"isSphere", false}});
    const SurfaceMesh m = sq->surfaceMesh(SurfaceMesh::kDefaultResolution);
    EXPECT_EQ(m.vertices.size(), 362u);
    const Real gap = radialGap(*sq, m);
    EXPECT_LT(gap, c.bound) << c.eps1 << " " << c.eps2;
    const Real fine = radialGap(*sq, sq->surfaceMesh(2 * SurfaceMesh::kDefaultResolution));
    EXPECT_LT(fine, 0.5 * gap) << c.eps1 << " " << c.eps2;
    EXPECT_TRUE(closedAndOriented(m));
    EXPECT_NEAR(enclosedVolume(m), sq->volume(), 0.02 * sq->volume());
    std::printf("superellipsoid 1 x %g x %g, eps %g %g: radial gap %.4f (k = 6), %.4f (k = 12)\n", c.ry, c.rz, c.eps1,
                c.eps2, gap, fine);
  }
}

// A box: 362 directions fall on 8 corners; the mesh is the box's hull, 12 triangles.
TEST(SurfaceMesh, PolytopeBecomesItsHull) {
  const Box box(Vector3r(0.3, 0.2, 0.1));
  const SurfaceMesh m = box.surfaceMesh(6);
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_TRUE(closedAndOriented(m));
  EXPECT_NEAR(enclosedVolume(m), box.volume(), 1e-12);
}

// A shape whose support has no z extent: its outline at z = 0, facing +z.
TEST(SurfaceMesh, FlatShapeGivesItsOutline) {
  const FlatEllipse e(0.4, 0.1);
  const SurfaceMesh m = e.surfaceMesh(4);
  ASSERT_EQ(m.vertices.size(), 49u);  // the centre and 48 outline points
  Real area = 0;
  for (std::size_t i = 1; i < m.vertices.size(); ++i) EXPECT_NEAR(e.insideFunction(m.vertices[i]), 1, 1e-12);
  for (const auto& v : m.vertices) EXPECT_EQ(v.z(), 0);
  for (const auto& t : m.triangles) {
    const Vector3r& a = m.vertices[static_cast<std::size_t>(t[0])];
    const Real z =
        (m.vertices[static_cast<std::size_t>(t[1])] - a).cross(m.vertices[static_cast<std::size_t>(t[2])] - a).z();
    EXPECT_GT(z, 0);
    area += z / 2;
  }
  EXPECT_NEAR(area, e.volume(), 0.02 * e.volume());
}

TEST(SurfaceMesh, RefusesABadResolution) {
  SphereShape s;
  s.radius = 1;
  EXPECT_THROW(s.surfaceMesh(0), std::invalid_argument);
}

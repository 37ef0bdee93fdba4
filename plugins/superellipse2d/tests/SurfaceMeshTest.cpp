// SPDX-License-Identifier: GPL-3.0-or-later
// The surfaces of the 2D shapes for pictures (ConvexShape::surfaceMesh): the superellipse and
// the disk as prisms of their outline extruded to z = +-thickness/2 -- vertices on the curve,
// closed and consistently oriented outward, enclosed volume close to area x thickness.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "Disk.hpp"
#include "Superellipse.hpp"
#include "sudodem/Registrar.hpp"

namespace sudodem {
namespace {

std::shared_ptr<Superellipse> make(double rx, double ry, double eps, double thickness) {
  return sudodem::make<Superellipse>(nlohmann::json{{"rx", rx}, {"ry", ry}, {"eps", eps}, {"thickness", thickness}});
}

/// Every directed edge appears once and its reverse once: the mesh is closed (each edge
/// shared by exactly two triangles) and its triangles are oriented consistently.
void expectClosedAndConsistent(const SurfaceMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " used twice in one direction";
    const auto back = directed.find({edge.second, edge.first});
    EXPECT_TRUE(back != directed.end() && back->second == 1)
        << "edge " << edge.first << "-" << edge.second << " has no partner";
  }
  // Euler characteristic of a sphere-like closed surface: V - E + F = 2.
  EXPECT_EQ(static_cast<long>(m.vertices.size()) - static_cast<long>(directed.size() / 2) +
                static_cast<long>(m.triangles.size()),
            2);
}

/// Signed volume by the divergence theorem: positive when the triangles face outward.
double enclosedVolume(const SurfaceMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6;
  return v;
}

/// Each triangle's normal points away from the body's centre (outward for a convex prism
/// about it).
void expectOutward(const SurfaceMesh& m) {
  for (const auto& t : m.triangles) {
    const Vector3r a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    const Vector3r n = (b - a).cross(c - a);
    EXPECT_GT(n.dot((a + b + c) / 3), 0) << "triangle " << t[0] << " " << t[1] << " " << t[2];
  }
}

/// The largest radial gap between the polygon of the end faces and the curve: at each edge's
/// midpoint (where a chord is farthest inside a convex curve, to second order), 1 - the
/// distance of the midpoint over the distance of the curve along the same ray; F is
/// homogeneous of degree 2/eps, so the curve's radius over the point's is F^(-eps/2).
double largestRadialGap(const Superellipse& s, const SurfaceMesh& m) {
  double gap = 0;
  const int ring = (static_cast<int>(m.vertices.size()) - 2) / 2;
  for (int i = 0; i < ring; ++i) {
    const Vector3r mid = (m.vertices[i] + m.vertices[(i + 1) % ring]) / 2;
    const double f = s.insideFunction(Vector3r(mid.x(), mid.y(), 0));
    EXPECT_LT(f, 1) << "the chord leaves the curve at " << i;
    gap = std::max(gap, 1 - std::pow(f, s.eps / 2));
  }
  return gap;
}

TEST(SuperellipseSurfaceMesh, IsThePrismOfTheOutline) {
  // Shapes of example 5 (ellipse 1.5 r x r), boxy, pointed and elongated ones.
  struct Case {
    double rx, ry, eps, thickness, gapBound;
  };
  // gapBound: the chord gap at k = 6 stated in Superellipse.hpp (measured: 0.09 %, ...).
  for (const Case c : {Case{0.75, 0.5, 1.0, 1.0, 2e-3}, Case{0.3, 0.1, 1.0, 0.05, 2e-3}, Case{1.0, 0.6, 0.3, 2.0, 7e-3},
                       Case{0.4, 0.7, 1.7, 0.5, 7e-3}, Case{0.02, 0.015, 0.6, 0.004, 7e-3}}) {
    SCOPED_TRACE(testing::Message() << "rx " << c.rx << " ry " << c.ry << " eps " << c.eps);
    const auto s = make(c.rx, c.ry, c.eps, c.thickness);
    const int k = SurfaceMesh::kDefaultResolution;
    const SurfaceMesh m = s->surfaceMesh(k);
    const int ring = 12 * k;
    ASSERT_EQ(m.vertices.size(), static_cast<std::size_t>(2 * ring + 2));
    ASSERT_EQ(m.triangles.size(), static_cast<std::size_t>(4 * ring));
    // Outline vertices on the curve (F = 1 to rounding: 1e-12) and at z = +-t/2 (exact).
    for (int i = 0; i < 2 * ring; ++i) {
      const Vector3r& p = m.vertices[i];
      EXPECT_NEAR(s->insideFunction(p), 1, 1e-12) << i;
      EXPECT_EQ(p.z(), i < ring ? -c.thickness / 2 : c.thickness / 2) << i;
    }
    EXPECT_EQ(m.vertices[2 * ring], Vector3r(0, 0, -c.thickness / 2));
    EXPECT_EQ(m.vertices[2 * ring + 1], Vector3r(0, 0, c.thickness / 2));
    expectClosedAndConsistent(m);
    expectOutward(m);
    const double gap = largestRadialGap(*s, m);
    EXPECT_LT(gap, c.gapBound);
    // The polygon lies inside the curve and misses at most the radial gap all round:
    // area x thickness x (1 - gap)^2 <= volume <= area x thickness.
    const double exact = s->area() * c.thickness, v = enclosedVolume(m);
    EXPECT_LE(v, exact * (1 + 1e-12));
    EXPECT_GE(v, exact * (1 - gap) * (1 - gap));
    // Doubling the resolution brings the polygon closer (chord gap ~ 1/k^2 where the
    // curvature is finite).
    EXPECT_LT(largestRadialGap(*s, s->surfaceMesh(2 * k)), gap / 2);
  }
}

TEST(SuperellipseSurfaceMesh, BadResolutionThrows) {
  EXPECT_THROW(make(1, 1, 1, 1)->surfaceMesh(0), std::invalid_argument);
}

TEST(DiskSurfaceMesh, IsACylinderNotASphere) {
  const auto d = sudodem::make<Disk>(nlohmann::json{{"radius", 0.4}, {"thickness", 0.1}});
  const int k = SurfaceMesh::kDefaultResolution, ring = 12 * k;
  const SurfaceMesh m = d->surfaceMesh(k);
  ASSERT_EQ(m.vertices.size(), static_cast<std::size_t>(2 * ring + 2));
  for (int i = 0; i < 2 * ring; ++i) {
    const Vector3r& p = m.vertices[i];
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 0.4, 1e-15) << i;
    EXPECT_EQ(p.z(), i < ring ? -0.05 : 0.05) << i;
  }
  expectClosedAndConsistent(m);
  expectOutward(m);
  // The regular 12 k-gon's area: (n/2) r^2 sin(2 pi/n), below pi r^2 by about (2 pi / n)^2 / 6.
  const double n = ring, polygon = n / 2 * 0.16 * std::sin(2 * std::numbers::pi / n);
  EXPECT_NEAR(enclosedVolume(m), polygon * 0.1, 1e-14);
  EXPECT_GT(enclosedVolume(m), d->volume() * (1 - 2e-3));
}

}  // namespace
}  // namespace sudodem

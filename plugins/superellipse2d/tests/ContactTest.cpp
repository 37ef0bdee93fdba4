// SPDX-License-Identifier: GPL-3.0-or-later
// Planar contacts of 2D superellipses (the SDK's PlanarContact through this plugin's
// functors): exact axis-aligned cases, random turned pairs against an independent
// polygon check and a dense scan of the overlap function, warm start against cold start,
// separated pairs, walls and disks against closed forms. The cost of a warm and a cold
// search is printed by the disabled test Timing (--gtest_also_run_disabled_tests).

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "Disk.hpp"
#include "Ig2_Sphere_Superellipse_SuperellipseGeom.hpp"
#include "Ig2_Superellipse_Superellipse_SuperellipseGeom.hpp"
#include "Ig2_Wall_Superellipse_SuperellipseGeom.hpp"
#include "Superellipse.hpp"
#include "sudodem/PlanarContact.hpp"
#include "sudodem/PlaneShape.hpp"
#include "sudodem/Registrar.hpp"
#include "sudodem/Scene.hpp"

namespace sudodem {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr int kScale = 8;  // the sanitizer build is 10-30x slower: fewer pairs and samples
#else
constexpr int kScale = 1;
#endif

constexpr double kPi = std::numbers::pi;

std::shared_ptr<Superellipse> make(double rx, double ry, double eps) {
  return sudodem::make<Superellipse>(nlohmann::json{{"rx", rx}, {"ry", ry}, {"eps", eps}});
}

Quaternionr turn(double angle) { return Quaternionr(AngleAxisr(angle, Vector3r::UnitZ())); }

/// A scene of two bodies; body 1 at the origin unturned unless set.
struct Pair {
  Scene scene;
  Contact c;
  Pair(std::shared_ptr<Shape> a, std::shared_ptr<Shape> b) {
    scene.dt = 1e-6;
    scene.bodies.add(std::move(a), 0, Vector3r::Zero());
    scene.bodies.add(std::move(b), 0, Vector3r::Zero());
    c.id1 = 0;
    c.id2 = 1;
  }
  void place(int i, const Vector3r& x, double angle) {
    scene.bodies.pos[static_cast<std::size_t>(i)] = x;
    scene.bodies.ori[static_cast<std::size_t>(i)] = turn(angle);
  }
  const SuperellipseGeom& geom() const { return static_cast<const SuperellipseGeom&>(*c.geom); }
};

/// The boundary point at polar angle psi of a turned, placed superellipse.
Vector3r polarPoint(const Superellipse& s, double psi, const Vector3r& x, double angle) {
  const double p = 2 / s.eps, c = std::cos(psi), sn = std::sin(psi);
  const double r = std::pow(std::pow(std::abs(c / s.rx), p) + std::pow(std::abs(sn / s.ry), p), -1 / p);
  return x + turn(angle) * Vector3r(r * c, r * sn, 0);
}

/// Penetration depth of two convex polygons (separating-axis theorem over both polygons'
/// edge normals; negative: separated, minus a lower bound of the gap). Inscribed polygons
/// of the shapes: their depth is at most the shapes'.
double polygonDepth(const std::vector<Vector3r>& A, const std::vector<Vector3r>& B) {
  double best = 1e300;
  for (const auto* P : {&A, &B}) {
    const std::size_t n = P->size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vector3r e = (*P)[(i + 1) % n] - (*P)[i];
      Vector3r u(e[1], -e[0], 0);
      u.normalize();
      double maxA = -1e300, minB = 1e300;
      for (const auto& v : A) maxA = std::max(maxA, u.dot(v));
      for (const auto& v : B) minB = std::min(minB, u.dot(v));
      double minA = 1e300, maxB = -1e300;
      for (const auto& v : A) minA = std::min(minA, u.dot(v));
      for (const auto& v : B) maxB = std::max(maxB, u.dot(v));
      best = std::min(best, std::min(maxA - minB, maxB - minA));
    }
  }
  return best;
}

TEST(SuperellipseContact, EllipsesAlongAnAxisAreExact) {
  // Two ellipses on the x axis (and, turned by 90 degrees, on y): depth a1 + a2 - d, normal
  // e_x, support points at the ends of the axes, contact point midway. Tolerance: rounding;
  // for the boxy eps 0.4 turned by 90 degrees the contact point only to 1e-3: cos(pi/2) is
  // 6e-17, not 0, and the support point of a near-flat face moves as the angle^(q-1)
  // (q = 2/(2-eps) = 1.25: 1e-4 here), which the depth does not feel.
  Ig2_Superellipse_Superellipse_SuperellipseGeom ig2;
  for (const double eps : {1.0, 0.4}) {
    Pair p(make(1.0, 0.5, eps), make(0.6, 0.3, eps));
    p.place(1, Vector3r(1.5, 0, 0), 0);
    ASSERT_TRUE(ig2.invoke(p.scene, p.c)) << eps;
    const auto& g = p.geom();
    EXPECT_NEAR(g.penetrationDepth, 0.1, 1e-12) << eps;
    EXPECT_NEAR((g.normal - Vector3r::UnitX()).norm(), 0, 1e-9) << eps;
    EXPECT_NEAR((g.point1 - Vector3r(1.0, 0, 0)).norm(), 0, 1e-9) << eps;
    EXPECT_NEAR((g.point2 - Vector3r(0.9, 0, 0)).norm(), 0, 1e-9) << eps;
    EXPECT_NEAR((g.contactPoint - Vector3r(0.95, 0, 0)).norm(), 0, 1e-9) << eps;
    // Both turned by 90 degrees, B below A: the long axes now along y.
    Pair q(make(1.0, 0.5, eps), make(0.6, 0.3, eps));
    q.place(0, Vector3r::Zero(), kPi / 2);
    q.place(1, Vector3r(0, -1.5, 0), kPi / 2);
    ASSERT_TRUE(ig2.invoke(q.scene, q.c)) << eps;
    EXPECT_NEAR(q.geom().penetrationDepth, 0.1, 1e-12) << eps;
    EXPECT_NEAR((q.geom().normal + Vector3r::UnitY()).norm(), 0, 1e-9) << eps;
    EXPECT_NEAR((q.geom().contactPoint - Vector3r(0, -0.95, 0)).norm(), 0, eps < 1 ? 1e-3 : 1e-9) << eps;
  }
  // Pointed tips (eps > 1) meeting on the axis: the curvature radius at a tip is 0, so
  // delta'' = -delta < 0 there and the axis is a maximum of the overlap; the shallowest
  // way out is oblique (depth below a1 + a2 - d, as a dense scan of 20000 angles says).
  const auto s1 = make(1.0, 0.5, 1.6), s2 = make(0.6, 0.3, 1.6);
  Pair p(s1, s2);
  p.place(1, Vector3r(1.5, 0, 0), 0);
  ASSERT_TRUE(ig2.invoke(p.scene, p.c));
  const ConvexBody A = ConvexBody::placed(*s1, Vector3r::Zero(), turn(0));
  const ConvexBody B = ConvexBody::placed(*s2, Vector3r(1.5, 0, 0), turn(0));
  double scan = 1e300;
  for (int i = 0; i < 20000; ++i) scan = std::min(scan, PlanarContact::overlap(A, B, 2 * kPi * i / 20000));
  EXPECT_LT(p.geom().penetrationDepth, 0.1 - 1e-3);
  EXPECT_LE(p.geom().penetrationDepth, scan + 1e-12);
  EXPECT_GE(p.geom().penetrationDepth, scan - 1e-4);
}

TEST(SuperellipseContact, TurnedPairsAgreeWithPolygonsAndADenseScan) {
  // Random pairs (eps 0.2 to 1.9, aspect ratios up to 5, random turns and offsets).
  // Polygon check: 720-gons inscribed in the shapes (uniform in polar angle), whose SAT
  // depth is at most the shapes': depth >= polygon depth - 1e-12 and depth <= polygon depth
  // + 3e-3 (the polygons' sag at a blocky corner). Dense scan: the overlap function on
  // 20000 angles; the search found the global minimum (depth <= scan + 1e-12) up to the
  // scan's resolution (>= scan - 3e-4 times the size).
  Ig2_Superellipse_Superellipse_SuperellipseGeom ig2;
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u01(0, 1);
  const double epsChoices[] = {0.2, 0.3, 0.5, 1.0, 1.5, 1.9};
  const int pairs = 40 / kScale, nPoly = 720, nScan = 20000 / kScale;
  int touching = 0, separated = 0;
  for (int k = 0; k < pairs; ++k) {
    const double e1 = epsChoices[rng() % 6], e2 = epsChoices[rng() % 6];
    const double a1 = 0.5 + 0.5 * u01(rng), a2 = 0.5 + 0.5 * u01(rng);
    const auto s1 = make(a1, a1 / (1 + 4 * u01(rng)), e1), s2 = make(a2, a2 / (1 + 4 * u01(rng)), e2);
    const double t1 = 2 * kPi * u01(rng), t2 = 2 * kPi * u01(rng), dir = 2 * kPi * u01(rng);
    const Vector3r x1(u01(rng), u01(rng), 0);
    const Vector3r uDir(std::cos(dir), std::sin(dir), 0);
    // Along uDir at a fraction of the distance where the projections on uDir just touch.
    const ConvexBody A = ConvexBody::placed(*s1, x1, turn(t1));
    ConvexBody B = ConvexBody::placed(*s2, Vector3r::Zero(), turn(t2));
    const double reach = A.supportRelative(uDir) + B.supportRelative(-uDir);
    const Vector3r x2 = x1 + (0.55 + 0.5 * u01(rng)) * reach * uDir;
    B.pos = x2;
    Pair p(s1, s2);
    p.place(0, x1, t1);
    p.place(1, x2, t2);
    std::vector<Vector3r> P1, P2;
    for (int i = 0; i < nPoly; ++i) {
      P1.push_back(polarPoint(*s1, 2 * kPi * i / nPoly, x1, t1));
      P2.push_back(polarPoint(*s2, 2 * kPi * i / nPoly, x2, t2));
    }
    const double poly = polygonDepth(P1, P2);
    double scan = 1e300;
    for (int i = 0; i < nScan; ++i) scan = std::min(scan, PlanarContact::overlap(A, B, 2 * kPi * i / nScan));
    const double size = std::min(s1->inscribedRadius(), s2->inscribedRadius());
    const bool hit = ig2.invoke(p.scene, p.c);
    SCOPED_TRACE("pair " + std::to_string(k) + " eps " + std::to_string(e1) + ", " + std::to_string(e2));
    if (poly > 1e-3) {
      ASSERT_TRUE(hit) << "polygon depth " << poly;
      ++touching;
      const auto& g = p.geom();
      EXPECT_GE(g.penetrationDepth, poly - 1e-12);
      EXPECT_LE(g.penetrationDepth, poly + 3e-3);
      EXPECT_LE(g.penetrationDepth, scan + 1e-12);
      EXPECT_GE(g.penetrationDepth, scan - 3e-4 * size);
      // The answer is self-consistent: the points are the supports along the normal.
      EXPECT_NEAR(g.normal.dot(g.point1 - g.point2), g.penetrationDepth, 1e-12);
      EXPECT_NEAR(std::abs(g.normal.norm() - 1), 0, 1e-12);
      EXPECT_EQ(g.normal[2], 0.0);
    } else if (scan < -1e-9) {
      EXPECT_FALSE(hit) << "scan " << scan;
      EXPECT_EQ(p.c.geom, nullptr);
      ++separated;
    }
  }
  // Not vacuous: both kinds occur.
  EXPECT_GE(touching, pairs / 4);
  EXPECT_GE(separated, 1);
}

TEST(SuperellipseContact, WarmStartAgreesWithColdStart) {
  // A touching pair moved and turned a little per step for 200 steps: the warm-started
  // search (last step's angle) gives the cold start's depth (1e-10 of the size) and normal
  // (1e-7) at every step.
  Ig2_Superellipse_Superellipse_SuperellipseGeom ig2;
  for (const double eps : {0.3, 1.0, 1.7}) {
    Pair warm(make(1.0, 0.4, eps), make(0.7, 0.35, eps));
    Vector3r x(1.2, 0.5, 0);
    double t1 = 0.2, t2 = -0.4;
    int steps = 0;
    for (int k = 0; k < 200 / kScale; ++k) {
      x += Vector3r(-1e-3, -0.5e-3, 0);
      t1 += 2e-3;
      t2 -= 3e-3;
      warm.place(0, Vector3r::Zero(), t1);
      warm.place(1, x, t2);
      const bool wasWarm = warm.c.geom != nullptr;
      const bool hit = ig2.invoke(warm.scene, warm.c);
      Pair cold(make(1.0, 0.4, eps), make(0.7, 0.35, eps));
      cold.place(0, Vector3r::Zero(), t1);
      cold.place(1, x, t2);
      const bool hitCold = ig2.invoke(cold.scene, cold.c);
      ASSERT_EQ(hit, hitCold) << "eps " << eps << " step " << k;
      if (!hit) {
        warm.c.reset();
        continue;
      }
      if (wasWarm) ++steps;
      EXPECT_NEAR(warm.geom().penetrationDepth, cold.geom().penetrationDepth, 1e-10) << "eps " << eps << " step " << k;
      EXPECT_LT((warm.geom().normal - cold.geom().normal).norm(), 1e-7) << "eps " << eps << " step " << k;
    }
    EXPECT_GT(steps, 20 / kScale) << "eps " << eps;
  }
}

TEST(SuperellipseContact, SeparatedPairsGiveNoContactAndKeepAHint) {
  Ig2_Superellipse_Superellipse_SuperellipseGeom ig2;
  Pair p(make(1.0, 0.2, 0.5), make(1.0, 0.2, 0.5));
  // Two flat bodies side by side, their bounding circles overlapping but their shapes not.
  p.place(0, Vector3r::Zero(), 0);
  p.place(1, Vector3r(0, 0.5, 0), 0.1);
  EXPECT_FALSE(ig2.invoke(p.scene, p.c));
  EXPECT_EQ(p.c.geom, nullptr);
  EXPECT_NE(p.c.narrowPhaseHint[1], 0);
  // The hint proves the next step's separation; a contact still starts when they touch.
  EXPECT_FALSE(ig2.invoke(p.scene, p.c));
  p.place(1, Vector3r(0, 0.3, 0), 0.1);
  EXPECT_TRUE(ig2.invoke(p.scene, p.c));
  // Beyond the bounding radii: no contact at all.
  Pair far(make(1.0, 0.2, 0.5), make(1.0, 0.2, 0.5));
  far.place(1, Vector3r(3, 0, 0), 0);
  EXPECT_FALSE(ig2.invoke(far.scene, far.c));
}

TEST(SuperellipseContact, WallDepthIsTheClosedForm) {
  // An ellipse turned by alpha above the line y = 0: its lowest point is
  // sqrt(a^2 sin^2 alpha + b^2 cos^2 alpha) below its centre.
  Ig2_Wall_Superellipse_SuperellipseGeom ig2;
  auto wall = std::make_shared<PlaneShape>();
  wall->axis = 1;
  wall->sense = 1;
  const double a = 0.02, b = 0.01;
  for (const double alpha : {0.0, 0.3, 1.0, 2.5}) {
    Pair p(wall, make(a, b, 1.0));
    const double y = 0.012;
    p.place(1, Vector3r(0.1, y, 0), alpha);
    const double lowest =
        std::sqrt(a * a * std::sin(alpha) * std::sin(alpha) + b * b * std::cos(alpha) * std::cos(alpha));
    const bool hit = p.scene.bodies.pos[1][1] < lowest;
    ASSERT_EQ(ig2.invoke(p.scene, p.c), hit) << alpha;
    if (!hit) continue;
    EXPECT_NEAR(p.geom().penetrationDepth, lowest - y, 1e-15) << alpha;
    EXPECT_NEAR((p.geom().normal - Vector3r::UnitY()).norm(), 0, 1e-15);
    EXPECT_NEAR(p.geom().point1[1], 0, 1e-15);
    EXPECT_NEAR(p.geom().point2[1], y - lowest, 1e-15);
  }
}

TEST(SuperellipseContact, DiskDepthIsTheClosedForm) {
  // A disk of radius r on the axes of a superellipse: depth rx + r - d (x axis), ry + r - d
  // (y axis); elsewhere r minus the distance of the centre from the boundary (dense
  // polygon of 200000 points, tolerance its resolution 1e-6).
  Ig2_Sphere_Superellipse_SuperellipseGeom ig2;
  const double r = 0.3;
  for (const double eps : {0.3, 1.0, 1.6}) {
    const auto s = make(1.0, 0.5, eps);
    const auto d = sudodem::make<Disk>(nlohmann::json{{"radius", r}});
    Pair px(d, s);
    px.place(0, Vector3r(1.2, 0, 0), 0);
    ASSERT_TRUE(ig2.invoke(px.scene, px.c));
    EXPECT_NEAR(px.geom().penetrationDepth, 0.1, 1e-12);
    EXPECT_NEAR((px.geom().normal + Vector3r::UnitX()).norm(), 0, 1e-9);
    Pair py(d, s);
    py.place(0, Vector3r(0, -0.75, 0), 0);
    ASSERT_TRUE(ig2.invoke(py.scene, py.c));
    EXPECT_NEAR(py.geom().penetrationDepth, 0.05, 1e-12);
    // Off the axes, the superellipse turned.
    Pair po(d, s);
    const Vector3r c(0.7, 0.55, 0);
    po.place(0, c, 0);
    po.place(1, Vector3r::Zero(), 0.4);
    double dist = 1e300;
    const int n = 200000 / kScale;
    for (int i = 0; i < n; ++i)
      dist = std::min(dist, (polarPoint(*s, 2 * kPi * i / n, Vector3r::Zero(), 0.4) - c).norm());
    const bool inside = s->insideFunction(turn(-0.4) * c) < 1;
    const double expected = inside ? r + dist : r - dist;
    ASSERT_EQ(ig2.invoke(po.scene, po.c), expected > 0) << eps;
    if (expected > 0) {
      EXPECT_NEAR(po.geom().penetrationDepth, expected, 1e-6 * kScale) << eps;
    }
  }
}

TEST(SuperellipseContact, PlanarSearchOfTwoDisksIsTheSphereFormula) {
  // The SDK's search is generic over ConvexShape: two disks give r1 + r2 - d along the
  // line of centres, the contact point r1 - depth / 2 from the first centre.
  const auto d1 = sudodem::make<Disk>(nlohmann::json{{"radius", 0.5}});
  const auto d2 = sudodem::make<Disk>(nlohmann::json{{"radius", 0.3}});
  const Vector3r x2(0.42, 0.56, 0);  // distance 0.7
  const PlanarContact solver;
  const PlanarContactResult r = solver.cold(ConvexBody::unturned(*d1, Vector3r::Zero()), ConvexBody::unturned(*d2, x2));
  ASSERT_TRUE(r.touching);
  EXPECT_NEAR(r.depth, 0.1, 1e-12);
  EXPECT_LT((r.normal - x2.normalized()).norm(), 1e-9);
  EXPECT_LT((0.5 * (r.point1 + r.point2) - 0.45 / 0.7 * x2).norm(), 1e-9);
}

TEST(SuperellipseContact, GeometryStateRoundTrips) {
  // A checkpoint restores the warm start (angle) and the surface points.
  Ig2_Superellipse_Superellipse_SuperellipseGeom ig2;
  Pair p(make(1.0, 0.5, 0.7), make(0.6, 0.3, 1.2));
  p.place(1, Vector3r(1.3, 0.4, 0), 0.5);
  ASSERT_TRUE(ig2.invoke(p.scene, p.c));
  nlohmann::json j;
  p.geom().saveState(j);
  SuperellipseGeom g;
  g.loadState(j);
  EXPECT_EQ(g.angle, p.geom().angle);
  EXPECT_EQ(g.point1, p.geom().point1);
  EXPECT_EQ(g.point2, p.geom().point2);
  EXPECT_EQ(g.penetrationDepth, p.geom().penetrationDepth);
  EXPECT_EQ(g.normal, p.geom().normal);
}

TEST(SuperellipseContact, DISABLED_Timing) {
  // The cost of one warm search (the pair moved a little since the last step) and of one
  // cold search (a contact that starts), eps 0.5 and 1.5, aspect ratio 2.
  Ig2_Superellipse_Superellipse_SuperellipseGeom ig2;
  for (const double eps : {0.5, 1.0, 1.5}) {
    const int n = 200000;
    Pair p(make(1.0, 0.5, eps), make(0.8, 0.4, eps));
    p.place(1, Vector3r(1.5, 0.3, 0), 0.3);
    ASSERT_TRUE(ig2.invoke(p.scene, p.c));
    auto t0 = std::chrono::steady_clock::now();
    long evals = 0;
    for (int k = 0; k < n; ++k) {
      p.place(1, Vector3r(1.5 + 1e-4 * std::sin(k * 1e-2), 0.3, 0), 0.3 + 1e-3 * std::cos(k * 1e-2));
      ig2.invoke(p.scene, p.c);
      evals += p.geom().evaluations;
    }
    const double warm = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / n;
    const double warmEvals = static_cast<double>(evals) / n;
    t0 = std::chrono::steady_clock::now();
    evals = 0;
    const int m = 20000;
    for (int k = 0; k < m; ++k) {
      p.c.reset();
      p.c.narrowPhaseHint[0] = p.c.narrowPhaseHint[1] = p.c.narrowPhaseHint[2] = 0;
      ig2.invoke(p.scene, p.c);
      evals += p.geom().evaluations;
    }
    const double cold = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / m;
    // One evaluation of the overlap with its derivatives, alone.
    const auto s1 = make(1.0, 0.5, eps), s2 = make(0.8, 0.4, eps);
    const ConvexBody A = ConvexBody::placed(*s1, Vector3r::Zero(), turn(0.1));
    const ConvexBody B = ConvexBody::placed(*s2, Vector3r(1.5, 0.3, 0), turn(0.3));
    t0 = std::chrono::steady_clock::now();
    double sink = 0;
    for (int k = 0; k < n; ++k) sink += PlanarContact::evaluate(A, B, 0.1 + 1e-6 * k).ddf;
    const double one = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / n;
    std::printf(
        "eps %.1f: warm %.3f us (%.2f evaluations), cold %.3f us (%.1f evaluations), one evaluation %.3f us%s\n", eps,
        warm, warmEvals, cold, static_cast<double>(evals) / m, one, sink == 0.12345 ? " " : "");
  }
}

}  // namespace
}  // namespace sudodem

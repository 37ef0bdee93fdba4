// SPDX-License-Identifier: GPL-3.0-or-later
// The superquadric shape against closed forms and brute force:
// - volume and principal inertia against reference values of the Beta-function closed
//   forms (docs/shapes/superquadrics.md) and an independent Monte-Carlo integration of the
//   inside-outside function;
// - the support point maximises n . x over a dense sampling of the surface, lies on the
//   surface, and its derivative matches finite differences;
// - the bounding radius and the AABB bound every sampled surface point and are tight;
// - the power-free support bound and the inscribed ball are conservative and tight.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "Bo1_Superquadrics_Aabb.hpp"
#include "SuperquadricBody.hpp"
#include "Superquadrics.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/Registrar.hpp"
#include "sudodem/Scene.hpp"

namespace sudodem {
namespace {

Superquadrics make(double rx, double ry, double rz, double e1, double e2, bool sphere = false) {
  return *sudodem::make<Superquadrics>(
      nlohmann::json{{"rx", rx}, {"ry", ry}, {"rz", rz}, {"eps1", e1}, {"eps2", e2}, {"isSphere", sphere}});
}

/// Surface points: the parametrisation (dense at edges and corners) and radial projections
/// of a longitude-latitude grid (even in angle), so that faces and corners are both covered.
std::vector<Vector3r> surfaceSamples(const Superquadrics& s, int n) {
  std::vector<Vector3r> pts;
  pts.reserve(static_cast<std::size_t>(4 * n * n));
  const double pi = std::numbers::pi;
  for (int i = 0; i < 2 * n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double p1 = -pi + 2 * pi * i / (2 * n), p2 = -pi / 2 + pi * j / n;
      pts.push_back(s.surfacePoint(p1, p2));
      const Vector3r u(std::cos(p1) * std::cos(p2), std::sin(p1) * std::cos(p2), std::sin(p2));
      // F(t u) = t^(2/eps2) F(u): the radial surface point.
      pts.push_back(u * std::pow(s.insideFunction(u), -s.eps2 / 2));
    }
  }
  return pts;
}

TEST(SuperquadricsMass, ClosedFormsMatchReferenceValues) {
  // Reference values of the closed forms (docs/shapes/superquadrics.md), printed to 5
  // decimals: tolerance 6e-6.
  const auto a = make(1, 0.7, 0.5, 1.4, 0.6);
  EXPECT_NEAR(a.volume(), 1.55172, 6e-6);
  EXPECT_NEAR(a.unitInertia()[0], 0.24497, 6e-6);
  EXPECT_NEAR(a.unitInertia()[1], 0.39559, 6e-6);
  EXPECT_NEAR(a.unitInertia()[2], 0.44004, 6e-6);
  const auto b = make(0.8, 0.5, 0.3, 0.5, 1.5);
  EXPECT_NEAR(b.volume(), 0.42652, 6e-6);
  EXPECT_NEAR(b.unitInertia()[0], 0.02761, 6e-6);
  EXPECT_NEAR(b.unitInertia()[1], 0.06218, 6e-6);
  EXPECT_NEAR(b.unitInertia()[2], 0.07888, 6e-6);
}

TEST(SuperquadricsMass, EllipsoidIsExact) {
  // eps1 = eps2 = 1: V = 4/3 pi abc, I_xx = V (b^2 + c^2)/5 per unit density; rounding only (1e-12).
  const auto e = make(0.3, 0.2, 0.1, 1, 1);
  const double V = 4.0 / 3.0 * std::numbers::pi * 0.3 * 0.2 * 0.1;
  EXPECT_NEAR(e.volume(), V, 1e-12 * V);
  EXPECT_NEAR(e.unitInertia()[0], V * (0.04 + 0.01) / 5, 1e-12 * V);
  EXPECT_NEAR(e.unitInertia()[1], V * (0.09 + 0.01) / 5, 1e-12 * V);
  EXPECT_NEAR(e.unitInertia()[2], V * (0.09 + 0.04) / 5, 1e-12 * V);
  const auto mp = e.massProperties(2650);
  EXPECT_NEAR(mp.mass, 2650 * V, 1e-9 * mp.mass);
}

TEST(SuperquadricsMass, OctahedronLimitIsExact) {
  // eps1 = eps2 = 2 gives |x|/a + |y|/b + |z|/c <= 1: V = 4/3 abc, I_zz = V (a^2 + b^2)/10 (1e-12).
  const auto o = make(1, 0.8, 0.6, 2, 2);
  const double V = 4.0 / 3.0 * 0.8 * 0.6;
  EXPECT_NEAR(o.volume(), V, 1e-12);
  EXPECT_NEAR(o.unitInertia()[2], V * (1 + 0.64) / 10, 1e-12);
  EXPECT_NEAR(o.unitInertia()[0], V * (0.64 + 0.36) / 10, 1e-12);
}

TEST(SuperquadricsMass, MonteCarloAgrees) {
  // Independent check: 2e6 uniform samples in the bounding box; tolerance 5 standard errors
  // of each estimate (so a failure is a real disagreement, not noise).
  struct Case {
    double rx, ry, rz, e1, e2;
  };
  const Case cases[] = {{1, 0.7, 0.5, 1.4, 0.6},
                        {0.8, 0.5, 0.3, 0.5, 1.5},
                        {1, 0.4, 0.2, 0.1, 0.1},
                        {0.5, 1, 0.7, 2, 0.3},
                        {1, 1, 1, 1.9, 1.9}};
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1, 1);
  // The tolerances follow N (standard errors): the sanitized build samples less.
#if defined(__SANITIZE_ADDRESS__)
  constexpr int N = 200000;
#else
  constexpr int N = 2000000;
#endif
  for (const auto& c : cases) {
    const auto s = make(c.rx, c.ry, c.rz, c.e1, c.e2);
    const double box = 8 * c.rx * c.ry * c.rz;
    double n = 0, sx = 0, sy = 0, sz = 0, ix = 0, iy = 0, iz = 0, ix2 = 0, iy2 = 0, iz2 = 0;
    for (int k = 0; k < N; ++k) {
      const Vector3r x(c.rx * u(rng), c.ry * u(rng), c.rz * u(rng));
      if (s.insideFunction(x) > 1) continue;
      n += 1;
      sx += x.x();
      sy += x.y();
      sz += x.z();
      const double a = x.y() * x.y() + x.z() * x.z(), b = x.x() * x.x() + x.z() * x.z(),
                   d = x.x() * x.x() + x.y() * x.y();
      ix += a;
      iy += b;
      iz += d;
      ix2 += a * a;
      iy2 += b * b;
      iz2 += d * d;
    }
    const double p = n / N;
    const double V = box * p, seV = box * std::sqrt(p * (1 - p) / N);
    SCOPED_TRACE(testing::Message() << c.rx << " " << c.ry << " " << c.rz << " eps " << c.e1 << " " << c.e2);
    EXPECT_NEAR(s.volume(), V, 5 * seV);
    // Inertia = box * E[(r^2) 1_inside]; standard error from the second moment.
    auto check = [&](double closed, double sum, double sum2) {
      const double mean = sum / N, var = sum2 / N - mean * mean;
      EXPECT_NEAR(closed, box * mean, 5 * box * std::sqrt(var / N));
    };
    check(s.unitInertia()[0], ix, ix2);
    check(s.unitInertia()[1], iy, iy2);
    check(s.unitInertia()[2], iz, iz2);
    // The mass centre is the body's position: each coordinate's mean within 5 standard errors.
    EXPECT_NEAR(sx / n, 0, 5 * c.rx / std::sqrt(n));
    EXPECT_NEAR(sy / n, 0, 5 * c.ry / std::sqrt(n));
    EXPECT_NEAR(sz / n, 0, 5 * c.rz / std::sqrt(n));
  }
}

// Random shapes per dense-sampling test; fewer under AddressSanitizer (the sampling is the cost).
#if defined(__SANITIZE_ADDRESS__)
constexpr int kShapeTrials = 14;
#else
constexpr int kShapeTrials = 40;
#endif

TEST(SuperquadricsSupport, MaximisesOverDenseSurfaceSampling) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ue(0.1, 2), ur(0.2, 1), un(-1, 1);
  for (int trial = 0; trial < kShapeTrials; ++trial) {
    const double e1 = trial == 0 ? 0.1 : trial == 1 ? 2 : ue(rng), e2 = trial == 0 ? 0.1 : trial == 1 ? 2 : ue(rng);
    const auto s = make(ur(rng), ur(rng), ur(rng), e1, e2);
    const auto pts = surfaceSamples(s, 200);
    for (int k = 0; k < 10; ++k) {
      Vector3r n(un(rng), un(rng), un(rng));
      if (k == 0) n = Vector3r(0, 0, 1);  // components exactly zero
      if (k == 1) n = Vector3r(1, -1, 0);
      n.normalize();
      Real h;
      const Vector3r p = s.supportPoint(n, h);
      double best = -1e300;
      for (const auto& x : pts) best = std::max(best, n.dot(x));
      SCOPED_TRACE(testing::Message() << "eps " << e1 << " " << e2 << " n " << n.transpose());
      // h = n . p exactly (rounding, 1e-12); p on the surface (F = 1 to 1e-9); no sample beats
      // h (1e-12: rounding); the samples come within 1 % of the size (grid resolution).
      EXPECT_NEAR(h, n.dot(p), 1e-12);
      EXPECT_NEAR(s.insideFunction(p), 1.0, 1e-9);
      EXPECT_LE(best, h + 1e-12);
      EXPECT_GE(best, h - 1e-2 * s.boundingRadius());
    }
  }
}

TEST(SuperquadricsSupport, DerivativeMatchesFiniteDifferences) {
  // J = d p / d n against central differences (step 1e-6): agreement to 1e-5 relative to |J|
  // for exponents away from the singular limits and directions off the coordinate planes.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ue(0.4, 1.8), ur(0.2, 1), un(0.2, 1);
  for (int trial = 0; trial < 50; ++trial) {
    const auto s = make(ur(rng), ur(rng), ur(rng), ue(rng), ue(rng));
    Vector3r n(un(rng), -un(rng), un(rng));
    n.normalize();
    Real h;
    Matrix3r J;
    s.supportPoint(n, h, &J);
    Matrix3r fd;
    const double eps = 1e-6;
    for (int j = 0; j < 3; ++j) {
      Vector3r a = n, b = n;
      a[j] += eps;
      b[j] -= eps;
      Real ha, hb;
      fd.col(j) = (s.supportPoint(a, ha) - s.supportPoint(b, hb)) / (2 * eps);
    }
    EXPECT_LT((fd - J).norm(), 1e-5 * J.norm() + 1e-9) << "J\n" << J << "\nfd\n" << fd;
    EXPECT_LT((J * n).norm(), 1e-9 * J.norm());  // h is 1-homogeneous: J n = 0
  }
}

TEST(SuperquadricsBounds, BoundingRadiusIsTightAndConservative) {
  // The farthest surface point of the unit superquadric: docs/shapes/superquadrics.md gives 1.39
  // (eps 0.4), 1.55 (0.2), 1.64 (0.1), all beyond SudoDEM's sqrt(2) bound (2 decimals: 6e-3).
  EXPECT_NEAR(make(1, 1, 1, 0.4, 0.4).boundingRadius(), 1.39, 6e-3);
  EXPECT_NEAR(make(1, 1, 1, 0.2, 0.2).boundingRadius(), 1.55, 6e-3);
  EXPECT_NEAR(make(1, 1, 1, 0.1, 0.1).boundingRadius(), 1.64, 6e-3);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ue(0.1, 2), ur(0.2, 1);
  for (int trial = 0; trial < 30; ++trial) {
    const auto s = make(ur(rng), ur(rng), ur(rng), ue(rng), ue(rng));
    double best = 0;
    for (const auto& x : surfaceSamples(s, 150)) best = std::max(best, x.norm());
    // Bounds every sample (1e-12 rounding) and is within 1e-9 of the best sample from above
    // or the sampling's resolution (1e-3) from below.
    EXPECT_GE(s.boundingRadius(), best * (1 - 1e-12));
    EXPECT_LE(s.boundingRadius(), best * (1 + 1e-3));
  }
}

TEST(SuperquadricsBounds, AabbIsExactForEveryOrientation) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ue(0.1, 2), ur(0.2, 1), un(-1, 1);
  for (int trial = 0; trial < kShapeTrials - 10; ++trial) {
    auto s = std::make_shared<Superquadrics>(make(ur(rng), ur(rng), ur(rng), ue(rng), ue(rng)));
    Scene scene;
    const BodyId id = scene.bodies.add(s, 0, Vector3r(0.3, -0.2, 1.0));
    const Quaternionr q = Quaternionr(un(rng), un(rng), un(rng), un(rng)).normalized();
    scene.bodies.ori[0] = q;
    sudodem::make<Bo1_Superquadrics_Aabb>()->invoke(scene, id);
    const Matrix3r R = q.toRotationMatrix();
    Vector3r lo = Vector3r::Constant(1e300), hi = Vector3r::Constant(-1e300);
    for (const auto& x : surfaceSamples(*s, 150)) {
      const Vector3r g = scene.bodies.pos[0] + R * x;
      lo = lo.cwiseMin(g);
      hi = hi.cwiseMax(g);
    }
    // Every sampled point inside (1e-12) and the box no more than 1 % of the size too big.
    const double tol = 1e-2 * s->boundingRadius();
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(scene.bodies.aabbMin[0][k], lo[k] + 1e-12);
      EXPECT_GE(scene.bodies.aabbMax[0][k], hi[k] - 1e-12);
      EXPECT_GE(scene.bodies.aabbMin[0][k], lo[k] - tol);
      EXPECT_LE(scene.bodies.aabbMax[0][k], hi[k] + tol);
    }
  }
}

TEST(SuperquadricsBounds, SupportBoundIsConservativeAndTight) {
  // The chord bound of each q-norm is at most 1.6 % too large (the largest chord gap of
  // (1 + r^q)^(1/q) with nodes r = k/4, over q = 2/(2 - eps), eps in [0.1, 2]), so the
  // two levels together at most 3.2 %; exact along the local axes.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> ue(0.1, 2), ur(0.2, 1);
  std::normal_distribution<double> un;
  std::vector<std::pair<double, double>> eps{{1, 1}, {2, 2}, {0.1, 0.1}, {1, 2}, {2, 0.1}, {0.5, 1.5}};
  for (int k = 0; k < 30; ++k) eps.emplace_back(ue(rng), ue(rng));
  double worst = 1;
  for (const auto& [e1, e2] : eps) {
    const auto s = make(ur(rng), ur(rng), ur(rng), e1, e2);
    for (int k = 0; k < 3; ++k) {
      const Vector3r axis = Vector3r::Unit(k);
      EXPECT_NEAR(s.supportBound(axis), s.supportValue(axis), 1e-11 * s.supportValue(axis));
    }
    for (int trial = 0; trial < 2000; ++trial) {
      const Vector3r n(un(rng), un(rng), un(rng));
      const double h = s.supportValue(n), b = s.supportBound(n);
      EXPECT_GE(b, h * (1 - 1e-14)) << "eps " << e1 << " " << e2;
      worst = std::max(worst, b / h);
    }
  }
  EXPECT_LE(worst, 1.0325);
  std::printf("largest supportBound / h over the samples: %.5f\n", worst);
}

TEST(SuperquadricsBounds, InscribedBallAndHullAreInside) {
  // The inscribed radius bounds the centre-surface distance from below (radial surface
  // points of the samples), equals min(rx, ry, rz) for eps <= 1, and is no more than the
  // norm-equivalence factor 2^(-1/2) per level below it for pointed shapes.
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> ue(0.1, 2), ur(0.2, 1), u01(0, 1);
  std::normal_distribution<double> un;
  EXPECT_NEAR(make(1, 0.7, 0.5, 0.8, 0.6).inscribedRadius(), 0.5, 1e-11);
  EXPECT_NEAR(make(1, 1, 1, 2, 2).inscribedRadius(), 0.5, 1e-11);  // octahedron: 1/sqrt(3) > 0.5
  for (int trial = 0; trial < 30; ++trial) {
    const auto s = make(ur(rng), ur(rng), ur(rng), ue(rng), ue(rng));
    double nearest = 1e300;
    for (const auto& x : surfaceSamples(s, 100)) nearest = std::min(nearest, x.norm());
    EXPECT_LE(s.inscribedRadius(), nearest);
    EXPECT_GE(s.inscribedRadius(), 0.5 * std::min({s.rx, s.ry, s.rz}) * (1 - 1e-9));
    // Points the hull test accepts are inside: x a random short step from a support
    // point p, mostly inwards along the normal (as the contact certificate uses it).
    const SuperquadricBody body = SuperquadricBody::superquadric(s, Vector3r::Zero(), Quaternionr::Identity());
    int accepted = 0;
    for (int k = 0; k < 400; ++k) {
      Vector3r n(un(rng), un(rng), un(rng));
      n.normalize();
      double h;
      const Vector3r p = s.supportPoint(n, h);
      const Vector3r jitter(un(rng), un(rng), un(rng));
      const Vector3r x = p - (u01(rng) * 0.3 * s.rx) * (n + 0.3 * jitter);
      if (!body.hullContains(p, x)) continue;
      ++accepted;
      EXPECT_LE(s.insideFunction(x), 1 + 1e-9) << "eps " << s.eps1 << " " << s.eps2;
    }
    EXPECT_GT(accepted, 0);
  }
}

TEST(SuperquadricsParams, ExponentOutsideRangeIsAClearError) {
  try {
    make(1, 1, 1, 0.05, 1);
    FAIL() << "expected a ParamError";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.pointer(), "/eps1");
    EXPECT_NE(std::string(e.what()).find("[0.1, 2]"), std::string::npos);
  }
  EXPECT_THROW(make(1, 1, 1, 1, 2.5), ParamError);
  EXPECT_THROW(make(1, 0.5, 1, 1, 1, true), ParamError);
  EXPECT_NO_THROW(make(1, 1, 1, 1, 1, true));
  EXPECT_FALSE(make(1, 1, 1, 1, 1, true).aspherical());
  EXPECT_TRUE(make(1, 1, 1, 1, 1).aspherical());
}

}  // namespace
}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
// The 2D superellipse and the disk as shapes: mass properties (closed forms of the ellipse,
// Monte Carlo elsewhere), support function (against a dense boundary sampling and finite
// differences), extreme radii, bounding boxes, parameter checks, dimension.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "Bo1_Superellipse_Aabb.hpp"
#include "Disk.hpp"
#include "Superellipse.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/Registrar.hpp"
#include "sudodem/Scene.hpp"

namespace sudodem {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr int kScale = 10;  // the sanitizer build is 10-30x slower: fewer samples
#else
constexpr int kScale = 1;
#endif

constexpr double kPi = std::numbers::pi;

std::shared_ptr<Superellipse> make(double rx, double ry, double eps, double thickness = 1) {
  return sudodem::make<Superellipse>(nlohmann::json{{"rx", rx}, {"ry", ry}, {"eps", eps}, {"thickness", thickness}});
}

/// The boundary point at polar angle psi (uniform in angle, unlike the surface parameter of
/// Superellipse::surfacePoint, whose points crowd at the corners of a boxy shape).
Vector3r polarPoint(const Superellipse& s, double psi) {
  const double p = 2 / s.eps, c = std::cos(psi), sn = std::sin(psi);
  const double r = std::pow(std::pow(std::abs(c / s.rx), p) + std::pow(std::abs(sn / s.ry), p), -1 / p);
  return {r * c, r * sn, 0};
}

TEST(Superellipse, EllipseAreaAndPolarMomentAreTheClosedForms) {
  // Ellipse (eps = 1): A = pi a b, J = pi a b (a^2 + b^2) / 4 (textbook; SudoDEM's code
  // has 4 times this J, docs/shapes/superellipses-2d.md). Tolerance: rounding of the
  // Beta functions through lgamma.
  for (const auto& [a, b] : {std::pair{1.0, 0.6}, std::pair{0.02, 0.005}, std::pair{3.0, 3.0}}) {
    const auto s = make(a, b, 1.0);
    EXPECT_NEAR(s->area(), kPi * a * b, 1e-12 * kPi * a * b);
    const double J = kPi * a * b * (a * a + b * b) / 4;
    EXPECT_NEAR(s->polarMoment(), J, 1e-12 * J);
    EXPECT_NEAR(s->momentXX(), kPi * a * a * a * b / 4, 1e-12 * J);
  }
  // A square-ish limit check: eps -> 0 tends to the rectangle 4 a b.
  EXPECT_NEAR(make(1, 0.5, 0.02)->area(), 2.0, 0.03);
}

TEST(Superellipse, AreaAndMomentsAgreeWithMonteCarlo) {
  // Uniform samples in the bounding rectangle; tolerance 5 standard errors of each
  // estimate (computed from the samples), so a failure is not chance.
  const int n = 400000 / kScale;
  for (const double eps : {0.5, 1.5}) {
    const double a = 1.0, b = 0.6;
    const auto s = make(a, b, eps);
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> ux(-a, a), uy(-b, b);
    const double box = 4 * a * b;
    double sA = 0, sA2 = 0, sX = 0, sX2 = 0, sJ = 0, sJ2 = 0;
    for (int i = 0; i < n; ++i) {
      const double x = ux(rng), y = uy(rng);
      if (s->insideFunction(Vector3r(x, y, 0)) > 1) continue;
      sA += 1;
      sA2 += 1;
      sX += x * x;
      sX2 += x * x * x * x;
      const double r2 = x * x + y * y;
      sJ += r2;
      sJ2 += r2 * r2;
    }
    auto check = [&](double sum, double sum2, double exact, const char* what) {
      const double mean = sum / n, var = sum2 / n - mean * mean;
      const double est = box * mean, se = box * std::sqrt(var / n);
      EXPECT_NEAR(est, exact, 5 * se) << what << " eps " << eps;
    };
    check(sA, sA2, s->area(), "area");
    check(sX, sX2, s->momentXX(), "int x^2");
    check(sJ, sJ2, s->polarMoment(), "polar moment");
  }
}

TEST(Superellipse, MassPropertiesAreThoseOfThePrism) {
  const auto s = make(0.02, 0.01, 0.7, 0.005);
  const double rho = 2650;
  const MassProperties mp = s->massProperties(rho);
  EXPECT_NEAR(mp.mass, rho * s->area() * 0.005, 1e-15);
  EXPECT_NEAR(mp.inertia[2], rho * s->polarMoment() * 0.005, 1e-18);
  // x and y: plate moment plus the prism's extent along z (parallel-axis theorem).
  const double tz = mp.mass * 0.005 * 0.005 / 12;
  EXPECT_NEAR(mp.inertia[0], rho * 0.005 * s->momentYY() + tz, 1e-18);
  EXPECT_NEAR(mp.inertia[1], rho * 0.005 * s->momentXX() + tz, 1e-18);
  EXPECT_GT(mp.inertia[0], 0);
  EXPECT_GT(mp.inertia[1], 0);
  EXPECT_NEAR(s->volume(), s->area() * 0.005, 1e-18);
  EXPECT_FALSE(s->aspherical());
}

TEST(Superellipse, SupportPointMaximisesOverTheBoundary) {
  // Dense boundary sampling (uniform in polar angle): h(n) bounds every sample and the
  // best sample comes within the sampling's resolution; the support point lies on the
  // surface and n . p = h.
  const int nb = 20000 / kScale;
  for (const double eps : {0.2, 0.6, 1.0, 1.4, 1.9}) {
    const auto s = make(1.0, 0.4, eps);
    std::vector<Vector3r> boundary;
    for (int i = 0; i < nb; ++i) boundary.push_back(polarPoint(*s, 2 * kPi * i / nb));
    for (int k = 0; k < 97; ++k) {
      const double t = 2 * kPi * (k + 0.31) / 97;
      const Vector3r n(std::cos(t), std::sin(t), 0);
      Real h;
      const Vector3r p = s->supportPoint(n, h);
      double best = -1e300;
      for (const auto& x : boundary) best = std::max(best, n.dot(x));
      EXPECT_GE(h, best - 1e-12) << "eps " << eps << " angle " << t;
      EXPECT_LE(h, best + 1e-3 * kScale) << "eps " << eps << " angle " << t;
      EXPECT_NEAR(n.dot(p), h, 1e-12);
      EXPECT_NEAR(s->insideFunction(p), 1.0, 1e-9) << "eps " << eps;
      EXPECT_EQ(p[2], 0.0);
      // The surface parameter form (SudoDEM's) gives points of the same curve.
      EXPECT_NEAR(s->insideFunction(s->surfacePoint(t)), 1.0, 1e-9);
      EXPECT_NEAR(s->supportValue(n), h, 1e-15);
    }
  }
}

TEST(Superellipse, SupportDerivativeMatchesFiniteDifferences) {
  // J t against the central difference of the support point along the tangent (step 1e-6;
  // tolerance 1e-5 relative, the difference's truncation error). Away from the axes,
  // where the derivative is finite.
  for (const double eps : {0.5, 1.0, 1.5}) {
    const auto s = make(0.8, 0.3, eps);
    for (const double t : {0.3, 1.1, 2.0, 4.0, 5.5}) {
      const Vector3r n(std::cos(t), std::sin(t), 0), tg(-std::sin(t), std::cos(t), 0);
      Real h;
      Matrix3r J;
      s->supportPoint(n, h, &J);
      const double e = 1e-6;
      const Vector3r np(std::cos(t + e), std::sin(t + e), 0), nm(std::cos(t - e), std::sin(t - e), 0);
      const Vector3r fd = (s->supportPoint(np, h) - s->supportPoint(nm, h)) / (2 * e);
      EXPECT_LT((J * tg - fd).norm(), 1e-5 * (1 + fd.norm())) << "eps " << eps << " angle " << t;
      EXPECT_LT((J * n).norm(), 1e-9);
    }
  }
}

TEST(Superellipse, ExtremeRadiiAgreeWithDenseSampling) {
  // 50000 boundary samples of a quadrant: the bounding radius is at least every sample and
  // at most the best within 1e-4 (sampling resolution at a boxy corner); likewise the inscribed radius from below.
  const int nb = 50000 / kScale;
  for (const double eps : {0.1, 0.3, 0.8, 1.0, 1.3, 1.8}) {
    for (const auto& [a, b] : {std::pair{1.0, 0.5}, std::pair{0.3, 1.2}, std::pair{1.0, 1.0}}) {
      const auto s = make(a, b, eps);
      double rmax = 0, rmin = 1e300;
      for (int i = 0; i < nb; ++i) {
        const double r = polarPoint(*s, 0.5 * kPi * i / nb).norm();
        rmax = std::max(rmax, r);
        rmin = std::min(rmin, r);
      }
      EXPECT_GE(s->boundingRadius(), rmax) << eps << " " << a << " " << b;
      EXPECT_LE(s->boundingRadius(), rmax * (1 + 1e-4 * kScale)) << eps << " " << a << " " << b;
      EXPECT_LE(s->inscribedRadius(), rmin) << eps << " " << a << " " << b;
      EXPECT_GE(s->inscribedRadius(), rmin * (1 - 1e-4 * kScale)) << eps << " " << a << " " << b;
      // Never looser than SudoDEM's bound 1.05 max(rx, ry) (x sqrt 2 if eps < 1).
      EXPECT_LE(s->boundingRadius(), 1.05 * std::max(a, b) * (eps < 1 ? std::sqrt(2.0) : 1.0));
    }
  }
}

TEST(Superellipse, BoundingBoxes) {
  Scene scene;
  const auto s = make(1.0, 0.3, 0.6);
  scene.bodies.add(s, 0, Vector3r(2, -1, 0));
  const double angle = 0.7;
  scene.bodies.ori[0] = Quaternionr(AngleAxisr(angle, Vector3r::UnitZ()));
  Bo1_Superellipse_Aabb bo1;
  // Default: the box of every orientation.
  bo1.invoke(scene, 0);
  EXPECT_NEAR(scene.bodies.aabbMax[0][0], 2 + s->boundingRadius(), 1e-15);
  EXPECT_NEAR(scene.bodies.aabbMin[0][1], -1 - s->boundingRadius(), 1e-15);
  EXPECT_EQ(scene.bodies.aabbMax[0][2], 0.0);
  // exact: the box of the turned body, against its dense boundary (within resolution).
  bo1.exact = true;
  bo1.invoke(scene, 0);
  const Matrix3r R = scene.bodies.ori[0].toRotationMatrix();
  Vector3r lo = Vector3r::Constant(1e300), hi = Vector3r::Constant(-1e300);
  const int nb = 100000 / kScale;
  for (int i = 0; i < nb; ++i) {
    const Vector3r x = Vector3r(2, -1, 0) + R * polarPoint(*s, 2 * kPi * i / nb);
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_LE(scene.bodies.aabbMin[0][k], lo[k] + 1e-12);
    EXPECT_GE(scene.bodies.aabbMax[0][k], hi[k] - 1e-12);
    EXPECT_NEAR(scene.bodies.aabbMin[0][k], lo[k], 1e-5 * kScale);
    EXPECT_NEAR(scene.bodies.aabbMax[0][k], hi[k], 1e-5 * kScale);
  }
}

TEST(Superellipse, RejectsBadParameters) {
  EXPECT_THROW(make(1, 1, 2.0), std::exception);
  EXPECT_THROW(make(1, 1, 0.0), std::exception);
  EXPECT_THROW(make(0, 1, 1.0), std::exception);
  EXPECT_THROW(make(1, -1, 1.0), std::exception);
  EXPECT_THROW(make(1, 1, 1.0, 0.0), std::exception);
  EXPECT_NO_THROW(make(1, 1, 1.99));
}

TEST(Superellipse, FitsOnlyTwoDimensions) {
  EXPECT_TRUE(make(1, 1, 1)->fitsDimension(2));
  EXPECT_FALSE(make(1, 1, 1)->fitsDimension(3));
  const auto d = sudodem::make<Disk>(nlohmann::json{{"radius", 0.5}});
  EXPECT_TRUE(d->fitsDimension(2));
  EXPECT_FALSE(d->fitsDimension(3));
}

TEST(Disk, MassPropertiesAreThoseOfTheCylinder) {
  const auto d = sudodem::make<Disk>(nlohmann::json{{"radius", 0.5}, {"thickness", 0.1}});
  const double rho = 1000, m = rho * kPi * 0.25 * 0.1;
  const MassProperties mp = d->massProperties(rho);
  EXPECT_NEAR(mp.mass, m, 1e-12 * m);
  EXPECT_NEAR(mp.inertia[2], 0.5 * m * 0.25, 1e-12 * m);
  EXPECT_NEAR(mp.inertia[0], m * (3 * 0.25 + 0.01) / 12, 1e-12 * m);
  EXPECT_DOUBLE_EQ(d->boundingRadius(), 0.5);
  EXPECT_FALSE(d->aspherical());
  // The default thickness is 1 m (SudoDEM's z_dim).
  EXPECT_NEAR(sudodem::make<Disk>(nlohmann::json{{"radius", 1.0}})->massProperties(1).mass, kPi, 1e-12);
}

}  // namespace
}  // namespace sudodem

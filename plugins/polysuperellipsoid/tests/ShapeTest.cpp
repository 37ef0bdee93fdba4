// SPDX-License-Identifier: GPL-3.0-or-later
// The poly-superellipsoid shape against closed forms and brute force:
// - volume, mass centre and the full inertia tensor (products of inertia included) against
//   a Monte-Carlo integration of the inside-outside function, with tolerances from the
//   sample's own standard errors; the closed forms of the superellipsoid when all octants
//   are equal (docs/shapes/polysuperellipsoids.md);
// - the principal frame diagonalises the tensor and is what the body turns by;
// - the support point maximises n . x over a dense sampling of the surface, lies on the
//   surface, and its derivative matches finite differences;
// - the AABB is exact for random orientations, the bounding radius and the inscribed
//   radius bound the sampled surface;
// - parameter errors name the parameter.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "Bo1_PolySuperellipsoid_Aabb.hpp"
#include "PolySuperellipsoid.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/Registrar.hpp"
#include "sudodem/Scene.hpp"

namespace sudodem {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr int kMonteCarlo = 20000;
constexpr int kSurface = 40;
constexpr int kTrials = 8;
#else
constexpr int kMonteCarlo = 400000;
constexpr int kSurface = 120;
constexpr int kTrials = 30;
#endif

using Axes = std::array<double, 6>;

std::shared_ptr<PolySuperellipsoid> make(const Axes& r, double e1, double e2) {
  return sudodem::make<PolySuperellipsoid>(
      nlohmann::json{{"rxyz", {r[0], r[1], r[2], r[3], r[4], r[5]}}, {"eps", {e1, e2}}});
}

double betaFn(double x, double y) { return std::exp(std::lgamma(x) + std::lgamma(y) - std::lgamma(x + y)); }

/// Surface points in the LOCAL frame (principal, about the mass centre): the parametrisation
/// of every octant (dense at edges and corners) and radial projections of an even
/// longitude-latitude grid (dense on the faces).
std::vector<Vector3r> surfaceSamples(const PolySuperellipsoid& s, int n) {
  std::vector<Vector3r> pts;
  pts.reserve(static_cast<std::size_t>(4 * n * (n + 1)));
  const double pi = std::numbers::pi;
  const Matrix3r Q = s.principalAxes();
  for (int i = 0; i < 2 * n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double p1 = -pi + 2 * pi * (i + 0.5) / (2 * n), p2 = -pi / 2 + pi * j / n;
      pts.push_back(Q.transpose() * (s.geometricSurfacePoint(p1, p2) - s.massCentre()));
      const Vector3r u(std::cos(p1) * std::cos(p2), std::sin(p1) * std::cos(p2), std::sin(p2));
      // Within an octant F(t u) = t^(2/eps2) F(u) (the octant of t u is that of u).
      const Vector3r g = u * std::pow(s.geometricInsideFunction(u), -s.eps2() / 2);
      pts.push_back(Q.transpose() * (g - s.massCentre()));
    }
  }
  return pts;
}

/// Monte-Carlo moments about the geometric centre with their standard errors.
struct McMoments {
  double V = 0, sV = 0;
  Vector3r first = Vector3r::Zero(), sFirst = Vector3r::Zero();
  Matrix3r second = Matrix3r::Zero(), sSecond = Matrix3r::Zero();
};

McMoments monteCarlo(const PolySuperellipsoid& s, int n, unsigned seed) {
  const auto& r = s.semiAxes();
  const Vector3r lo(-r[1], -r[3], -r[5]), hi(r[0], r[2], r[4]);
  const double box = (hi - lo).prod();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  // Sums of f and f^2 for f = indicator * (1, x_i, x_i x_j).
  double s0 = 0;
  Vector3r s1 = Vector3r::Zero(), q1 = Vector3r::Zero();
  Matrix3r s2 = Matrix3r::Zero(), q2 = Matrix3r::Zero();
  for (int k = 0; k < n; ++k) {
    const Vector3r x(lo[0] + (hi[0] - lo[0]) * u(rng), lo[1] + (hi[1] - lo[1]) * u(rng),
                     lo[2] + (hi[2] - lo[2]) * u(rng));
    if (s.geometricInsideFunction(x) >= 1) continue;
    s0 += 1;
    s1 += x;
    q1 += x.cwiseProduct(x);
    const Matrix3r xx = x * x.transpose();
    s2 += xx;
    q2 += xx.cwiseProduct(xx);
  }
  McMoments m;
  const double N = n;
  auto err = [&](double sum, double sumSq) {
    return box * std::sqrt(std::max(sumSq / N - (sum / N) * (sum / N), 0.0) / N);
  };
  m.V = box * s0 / N;
  m.sV = err(s0, s0);
  for (int i = 0; i < 3; ++i) {
    m.first[i] = box * s1[i] / N;
    m.sFirst[i] = err(s1[i], q1[i]);
    for (int j = 0; j < 3; ++j) {
      m.second(i, j) = box * s2(i, j) / N;
      m.sSecond(i, j) = err(s2(i, j), q2(i, j));
    }
  }
  return m;
}

TEST(PolySuperellipsoidMass, ReferenceGrainMatchesExactValues) {
  // docs/shapes/polysuperellipsoids.md: rxyz (1, 0.5, 0.8, 1.5, 0.2, 0.4), eps (1, 1) is eight
  // eighth-ellipsoids: V = pi/6 (rx+ + rx-)(ry+ + ry-)(rz+ + rz-) and the centroid
  // 3/8 (r+ - r-) per axis, exactly (1e-12).
  const auto s = make({1, 0.5, 0.8, 1.5, 0.2, 0.4}, 1, 1);
  EXPECT_NEAR(s->volume(), std::numbers::pi / 6 * 1.5 * 2.3 * 0.6, 1e-12);
  EXPECT_NEAR(s->volume(), 1.08385, 5e-6);  // the value of the reference (5 decimals)
  EXPECT_NEAR(s->massCentre()[0], 0.1875, 1e-12);
  EXPECT_NEAR(s->massCentre()[1], -0.2625, 1e-12);
  EXPECT_NEAR(s->massCentre()[2], -0.0750, 1e-12);
}

TEST(PolySuperellipsoidMass, FullTensorMatchesMonteCarlo) {
  // Tolerance 5 standard errors of each Monte-Carlo estimate (from the sample itself: with
  // 4e5 samples about 0.2 % of the volume, 0.3 % of a moment), several exponents.
  struct Case {
    Axes r;
    double e1, e2;
  };
  const Case cases[] = {{{1, 0.5, 0.8, 1.5, 0.2, 0.4}, 1, 1},
                        {{1, 0.5, 0.8, 1.5, 0.2, 0.4}, 0.6, 1.2},
                        {{0.7, 1.2, 0.4, 0.9, 1.1, 0.3}, 1.3, 0.7}};
  unsigned seed = 1;
  for (const auto& c : cases) {
    const auto s = make(c.r, c.e1, c.e2);
    const McMoments m = monteCarlo(*s, kMonteCarlo, seed++);
    EXPECT_NEAR(s->volume(), m.V, 5 * m.sV);
    const Vector3r first = s->massCentre() * s->volume();
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(first[i], m.first[i], 5 * m.sFirst[i]) << "axis " << i;
    // Second moments about the geometric centre, from the exact inertia: S = tr(I)/2 - I.
    const Matrix3r& I0 = s->inertiaAboutGeometricCentre();
    const Matrix3r S = 0.5 * I0.trace() * Matrix3r::Identity() - I0;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(S(i, j), m.second(i, j), 5 * m.sSecond(i, j)) << i << j;
    }
    // The products of inertia are measurably nonzero for this grain (SudoDEM drops them).
    if (c.e1 == 1 && c.e2 == 1) {
      EXPECT_GT(std::abs(m.second(0, 1)), 10 * m.sSecond(0, 1));
      std::printf("eps (1,1): I about the mass centre (geometric frame)\n");
      for (int i = 0; i < 3; ++i) {
        const auto& G = s->geometricInertia();
        std::printf("  %.6f %.6f %.6f\n", G(i, 0), G(i, 1), G(i, 2));
      }
    }
  }
}

TEST(PolySuperellipsoidMass, EqualOctantsAreTheSuperellipsoidClosedForms) {
  // Jaklic et al. 2000 (docs/shapes/superquadrics.md): V = 2 a B(e1/2, e1/2) B(e2/2 + 1, e2),
  // Ixx = a/2 (ry^2 b1 + 4 rz^2 b2), Iyy = a/2 (rx^2 b1 + 4 rz^2 b2), Izz = a/2 (rx^2 + ry^2) b1
  // with a = rx ry rz e1 e2; the centre at the origin, no products, no turn: 1e-12 relative.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ue(0.2, 1.9), ur(0.2, 1.5);
  for (int trial = 0; trial < 20; ++trial) {
    const double rx = ur(rng), ry = ur(rng), rz = ur(rng), e1 = ue(rng), e2 = ue(rng);
    const auto s = make({rx, rx, ry, ry, rz, rz}, e1, e2);
    const double a = rx * ry * rz * e1 * e2;
    const double V = 2 * a * betaFn(e1 / 2, e1 / 2) * betaFn(e2 / 2 + 1, e2);
    const double b1 = betaFn(1.5 * e1, e1 / 2) * betaFn(e2 / 2, 2 * e2 + 1);
    const double b2 = betaFn(e1 / 2, e1 / 2 + 1) * betaFn(1.5 * e2, e2 + 1);
    const Vector3r I(0.5 * a * (ry * ry * b1 + 4 * rz * rz * b2), 0.5 * a * (rx * rx * b1 + 4 * rz * rz * b2),
                     0.5 * a * (rx * rx + ry * ry) * b1);
    EXPECT_NEAR(s->volume(), V, 1e-12 * V);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(s->unitInertia()[k], I[k], 1e-12 * I[k]);
    EXPECT_LT(s->massCentre().norm(), 1e-14);
    const Matrix3r& G = s->geometricInertia();
    EXPECT_EQ(G(0, 1), 0.0);
    EXPECT_EQ(G(0, 2), 0.0);
    EXPECT_EQ(G(1, 2), 0.0);
    EXPECT_TRUE(s->massProperties(1).principalFrame.coeffs() == Quaternionr::Identity().coeffs());
  }
}

TEST(PolySuperellipsoidMass, PrincipalFrameDiagonalisesTheTensor) {
  // Q^T I Q = diag(moments) to rounding (1e-12 of the trace), Q a rotation, and the body's
  // principal frame is Q; mass = density V.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> ue(0.2, 1.9), ur(0.2, 1.5);
  for (int trial = 0; trial < 20; ++trial) {
    const auto s = make({ur(rng), ur(rng), ur(rng), ur(rng), ur(rng), ur(rng)}, ue(rng), ue(rng));
    const Matrix3r& Q = s->principalAxes();
    const Matrix3r D = Q.transpose() * s->geometricInertia() * Q;
    const double tr = s->geometricInertia().trace();
    EXPECT_LT((D - Matrix3r(s->unitInertia().asDiagonal())).norm(), 1e-12 * tr);
    EXPECT_NEAR(Q.determinant(), 1, 1e-12);
    const MassProperties mp = s->massProperties(2500);
    EXPECT_LT((mp.principalFrame.toRotationMatrix() - Q).norm(), 1e-14);
    EXPECT_NEAR(mp.mass, 2500 * s->volume(), 1e-12 * mp.mass);
    EXPECT_LT((mp.inertia - 2500 * s->unitInertia()).norm(), 1e-12 * mp.inertia.norm());
  }
}

TEST(PolySuperellipsoidSupport, MaximisesOverDenseSurfaceSampling) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> ue(0.3, 1.8), ur(0.2, 1.2);
  std::normal_distribution<double> un(0, 1);
  for (int shape = 0; shape < 6; ++shape) {
    const auto s = make({ur(rng), ur(rng), ur(rng), ur(rng), ur(rng), ur(rng)}, ue(rng), ue(rng));
    const auto pts = surfaceSamples(*s, kSurface);
    for (int trial = 0; trial < 20; ++trial) {
      const Vector3r n = Vector3r(un(rng), un(rng), un(rng)).normalized();
      Real h;
      const Vector3r p = s->supportPoint(n, h);
      double best = -1e300;
      for (const auto& x : pts) best = std::max(best, n.dot(x));
      // On the surface (1e-9), h = n . p (1e-12), no sample beyond it (1e-12) and the best
      // sample within the sampling's resolution (1 % of the size) of it.
      EXPECT_NEAR(h, n.dot(p), 1e-12);
      EXPECT_NEAR(s->insideFunction(p), 1.0, 1e-9);
      EXPECT_LE(best, h + 1e-12);
      EXPECT_GE(best, h - 1e-2 * s->boundingRadius());
    }
  }
}

TEST(PolySuperellipsoidSupport, DerivativeMatchesFiniteDifferences) {
  // J = d p / d n against central differences (step 1e-6): agreement to 1e-5 relative to |J|
  // for exponents away from the singular limits and directions off the coordinate planes of
  // the geometric frame (where the octant's semi-axes change, J jumps).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ue(0.4, 1.8), ur(0.2, 1), un(0.2, 1), us(0, 1);
  for (int trial = 0; trial < kTrials; ++trial) {
    const auto s = make({ur(rng), ur(rng), ur(rng), ur(rng), ur(rng), ur(rng)}, ue(rng), ue(rng));
    Vector3r ng(un(rng), un(rng), un(rng));
    for (int k = 0; k < 3; ++k) ng[k] *= us(rng) < 0.5 ? -1 : 1;
    const Vector3r n = (s->principalAxes().transpose() * ng).normalized();
    Real h;
    Matrix3r J;
    s->supportPoint(n, h, &J);
    Matrix3r fd;
    const double d = 1e-6;
    for (int j = 0; j < 3; ++j) {
      Vector3r a = n, b = n;
      a[j] += d;
      b[j] -= d;
      Real ha, hb;
      fd.col(j) = (s->supportPoint(a, ha) - s->supportPoint(b, hb)) / (2 * d);
    }
    EXPECT_LT((fd - J).norm(), 1e-5 * J.norm() + 1e-9) << "J\n" << J << "\nfd\n" << fd;
    EXPECT_LT((J * n).norm(), 1e-9 * J.norm());  // h is 1-homogeneous: J n = 0
    EXPECT_LT((J - J.transpose()).norm(), 1e-12 * J.norm());
  }
}

TEST(PolySuperellipsoidBounds, AabbIsExactForEveryOrientation) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ue(0.2, 1.9), ur(0.2, 1), un(-1, 1);
  for (int trial = 0; trial < 12; ++trial) {
    const auto s = make({ur(rng), ur(rng), ur(rng), ur(rng), ur(rng), ur(rng)}, ue(rng), ue(rng));
    Scene scene;
    const BodyId id = scene.bodies.add(s, 0, Vector3r(0.3, -0.2, 1.0));
    const Quaternionr q = Quaternionr(un(rng), un(rng), un(rng), un(rng)).normalized();
    scene.bodies.ori[0] = q;
    sudodem::make<Bo1_PolySuperellipsoid_Aabb>()->invoke(scene, id);
    const Matrix3r R = q.toRotationMatrix();
    Vector3r lo = Vector3r::Constant(1e300), hi = Vector3r::Constant(-1e300);
    for (const auto& x : surfaceSamples(*s, kSurface)) {
      const Vector3r g = scene.bodies.pos[0] + R * x;
      lo = lo.cwiseMin(g);
      hi = hi.cwiseMax(g);
    }
    // Every sampled point inside (1e-12) and the box no more than 1 % of the size too big
    // (the sampling's resolution).
    const double tol = 1e-2 * s->boundingRadius();
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(scene.bodies.aabbMin[0][k], lo[k] + 1e-12);
      EXPECT_GE(scene.bodies.aabbMax[0][k], hi[k] - 1e-12);
      EXPECT_GE(scene.bodies.aabbMin[0][k], lo[k] - tol);
      EXPECT_LE(scene.bodies.aabbMax[0][k], hi[k] + tol);
    }
  }
}

TEST(PolySuperellipsoidBounds, BoundingAndInscribedRadiiBoundTheSurface) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ue(0.1, 1.95), ur(0.05, 1);
  for (int trial = 0; trial < 12; ++trial) {
    const auto s = make({ur(rng), ur(rng), ur(rng), ur(rng), ur(rng), ur(rng)}, ue(rng), ue(rng));
    double far = 0, near = 1e300;
    for (const auto& x : surfaceSamples(*s, kSurface)) {
      far = std::max(far, x.norm());
      near = std::min(near, x.norm());
    }
    // The bounding radius bounds every sample (1e-12) and is within the sampling's resolution
    // (1e-2) of the farthest; the inscribed radius is positive and below the nearest.
    EXPECT_GE(s->boundingRadius(), far * (1 - 1e-12));
    EXPECT_LE(s->boundingRadius(), far * (1 + 1e-2));
    EXPECT_GT(s->inscribedRadius(), 0);
    EXPECT_LE(s->inscribedRadius(), near);
  }
  // A boxy grain with sqrt(3)-like corners: beyond SudoDEM's sqrt(2) max(r) rule.
  const auto box = make({1, 1, 1, 1, 1, 1}, 0.1, 0.1);
  EXPECT_GT(box->boundingRadius(), 1.6);
}

TEST(PolySuperellipsoidParams, BadParametersAreClearErrors) {
  try {
    make({1, 1, 1, -0.5, 1, 1}, 1, 1);
    FAIL() << "expected a ParamError";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.pointer(), "/rxyz/3");
    EXPECT_NE(std::string(e.what()).find("ry-"), std::string::npos);
  }
  try {
    make({1, 1, 1, 1, 1, 1}, 1, 2);
    FAIL() << "expected a ParamError";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.pointer(), "/eps/1");
    EXPECT_NE(std::string(e.what()).find("(0, 2)"), std::string::npos);
  }
  EXPECT_THROW(make({1, 1, 1, 1, 1, 1}, 0, 1), ParamError);
  EXPECT_THROW(sudodem::make<PolySuperellipsoid>(nlohmann::json{{"rxyz", {1, 1, 1}}}), ParamError);
  EXPECT_THROW(sudodem::make<PolySuperellipsoid>(nlohmann::json{{"rxyz", {1, 1, 1, 1, 1, "a"}}}), ParamError);
  EXPECT_NO_THROW(make({1, 1, 1, 1, 1, 1}, 1, 1));
  EXPECT_TRUE(make({1, 1, 1, 1, 1, 1}, 1, 1)->aspherical());
}

}  // namespace
}  // namespace sudodem

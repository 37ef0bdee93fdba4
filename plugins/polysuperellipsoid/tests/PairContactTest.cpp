// SPDX-License-Identifier: GPL-3.0-or-later
// Particle contacts of poly-superellipsoids through the SDK's common-normal search
// (sudodem/CommonNormalSolver.hpp, as Ig2_PolySuperellipsoid_PolySuperellipsoid places them):
// - random touching pairs agree with the SDK's GJK/EPA routine (margins 0) on depth and
//   normal (worst errors printed);
// - swapping the bodies reverses the normal and keeps depth and points;
// - the CPU cost of a warm-started contact search (printed, not asserted; the superellipsoid
//   figure of the same protocol is printed by the physics test PolySuperellipsoidPairs).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>
#include <vector>

#include "Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom.hpp"
#include "PolySuperellipsoid.hpp"
#include "sudodem/CommonNormalSolver.hpp"
#include "sudodem/ConvexContact.hpp"
#include "sudodem/Registrar.hpp"

namespace sudodem {
namespace {

using Functor = Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom;

PolySuperellipsoid make(const std::array<double, 6>& r, double e1, double e2) {
  return *sudodem::make<PolySuperellipsoid>(
      nlohmann::json{{"rxyz", {r[0], r[1], r[2], r[3], r[4], r[5]}}, {"eps", {e1, e2}}});
}

Quaternionr randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  return Quaternionr(n(rng), n(rng), n(rng), n(rng)).normalized();
}

/// B placed along the unit u from A where the projections on u overlap by the factor
/// (1 - factor) of the touching distance.
void placeAlong(const ConvexBody& A, ConvexBody& B, const Vector3r& u, double factor) {
  Real ha, hb;
  A.support(u, ha, nullptr);
  B.pos.setZero();
  B.support(-u, hb, nullptr);
  B.pos = A.pos + factor * (ha - u.dot(A.pos) + hb) * u;
}

convex::PlacedShape placed(const ConvexBody& b) {
  convex::PlacedShape p;
  p.shape = b.shape;
  p.pos = b.pos;
  p.R = b.R;
  p.size = b.reach;
  return p;
}

// Each shape's configure() takes a few milliseconds (its bounding-radius search), EPA on
// curved bodies a few more: few pairs.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kPairs = 8;
constexpr int kSteps = 500;
#else
constexpr int kPairs = 40;
constexpr int kSteps = 20000;
#endif

TEST(PolySuperellipsoidContact, AgreesWithGjkEpaOnRandomTouchingPairs) {
  // Semi-axes 0.05-0.15 m per half-axis, exponents 0.5-1.8 (smooth: Newton decides; the
  // box-like ones are decided by GJK/EPA itself), random orientations, overlapping by
  // 3-15 % along a random direction. EPA's normal is the minimum of f to within its tolerance
  // (relative 1e-9 of the size in the support distance, so the normal to about its square
  // root on curved surfaces, and the overlap along it above the minimum by second order):
  // depths agree to 1e-6 of the size, normals to 1e-3 rad. (Overlapping projections on one
  // direction do not make the bodies touch: both routines must agree on which do.)
  const CommonNormalSolver solver;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ur(0.05, 0.15), ue(0.5, 1.8), un(-1, 1), uf(0.85, 0.97);
  double worstDepth = 0, worstAngle = 0;
  int compared = 0;
  for (int k = 0; k < kPairs; ++k) {
    const auto s1 = make({ur(rng), ur(rng), ur(rng), ur(rng), ur(rng), ur(rng)}, ue(rng), ue(rng));
    const auto s2 = make({ur(rng), ur(rng), ur(rng), ur(rng), ur(rng), ur(rng)}, ue(rng), ue(rng));
    const ConvexBody A = Functor::body(s1, Vector3r(0.2, -0.1, 0.3), randomRotation(rng));
    ConvexBody B = Functor::body(s2, Vector3r::Zero(), randomRotation(rng));
    placeAlong(A, B, Vector3r(un(rng), un(rng), un(rng)).normalized(), uf(rng));
    const auto r = solver.solve(A, B, B.pos - A.pos, false);
    convex::WarmStart ws;
    const convex::Result g = convex::contact(placed(A), placed(B), ws);
    SCOPED_TRACE(testing::Message() << "pair " << k << " depth " << r.depth << " gjk " << g.depth << " stage "
                                    << r.stage);
    ASSERT_EQ(r.touching, g.touching);
    if (!g.touching) continue;
    ++compared;
    const double size = std::min(A.reach, B.reach);
    const double dd = std::abs(r.depth - g.depth) / size;
    const double angle = std::acos(std::clamp(r.normal.dot(g.normal), -1.0, 1.0));
    worstDepth = std::max(worstDepth, dd);
    worstAngle = std::max(worstAngle, angle);
    EXPECT_LT(dd, 1e-6);
    EXPECT_LT(angle, 1e-3);
  }
  std::printf(
      "poly-superellipsoid vs GJK/EPA: %d touching pairs, worst depth difference %.3g of the size, worst "
      "normal angle %.3g rad\n",
      compared, worstDepth, worstAngle);
  EXPECT_GE(compared, kPairs / 5);
}

TEST(PolySuperellipsoidContact, SwappingTheBodiesReversesTheNormal) {
  // The same optimum from the other side: agreement to the solver's tolerance (1e-9).
  const CommonNormalSolver solver;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ur(0.05, 0.15), ue(0.3, 1.9), un(-1, 1), uf(0.95, 1.0);
  int touching = 0;
  for (int k = 0; k < kPairs / 4; ++k) {
    const auto s1 = make({ur(rng), ur(rng), ur(rng), ur(rng), ur(rng), ur(rng)}, ue(rng), ue(rng));
    const auto s2 = make({ur(rng), ur(rng), ur(rng), ur(rng), ur(rng), ur(rng)}, ue(rng), ue(rng));
    const ConvexBody A = Functor::body(s1, Vector3r(0.1, 0.2, 0.3), randomRotation(rng));
    ConvexBody B = Functor::body(s2, Vector3r::Zero(), randomRotation(rng));
    placeAlong(A, B, Vector3r(un(rng), un(rng), un(rng)).normalized(), uf(rng));
    const auto r12 = solver.solve(A, B, B.pos - A.pos, false), r21 = solver.solve(B, A, A.pos - B.pos, false);
    SCOPED_TRACE(testing::Message() << "pair " << k);
    ASSERT_EQ(r12.touching, r21.touching);
    if (!r12.touching) continue;
    ++touching;
    EXPECT_NEAR((r12.normal + r21.normal).norm(), 0, 1e-9);
    EXPECT_NEAR(r12.depth, r21.depth, 1e-9);
    EXPECT_NEAR((r12.point1 - r21.point2).norm(), 0, 1e-9);
    EXPECT_NEAR((r12.point2 - r21.point1).norm(), 0, 1e-9);
  }
  EXPECT_GE(touching, kPairs / 20);
}

TEST(PolySuperellipsoidContact, WarmStartedContactCost) {
  // The protocol of the superquadric plugin's CommonNormal.WarmStartedContactCost: B turns
  // by 1e-4 rad per step and moves around A, overlapping by about 1 % of the size, and each
  // step's search starts from the predicted normal. Two asymmetric poly-superellipsoids.
  CommonNormalSolver solver;
  const auto s1 = make({0.1, 0.07, 0.07, 0.05, 0.05, 0.08}, 0.8, 1.3);
  const auto s2 = make({0.1, 0.06, 0.05, 0.07, 0.06, 0.04}, 1.4, 0.9);
  Quaternionr q2 = Quaternionr(0.3, 0.5, -0.2, 0.6).normalized();
  const ConvexBody A = Functor::body(s1, Vector3r::Zero(), Quaternionr(0.8, 0.1, 0.4, -0.2).normalized());
  Vector3r u = Vector3r(0.3, 0.5, 0.8).normalized();
  std::vector<ConvexBody> states;
  states.reserve(kSteps);
  const Quaternionr dq(AngleAxisr(1e-4, Vector3r(0.2, 0.9, -0.4).normalized()));
  const Quaternionr du(AngleAxisr(1e-4, Vector3r(0.7, -0.1, 0.3).normalized()));
  double factor = 1;
  for (int k = 0; k < kSteps; ++k) {
    q2 = (dq * q2).normalized();
    u = du * u;
    ConvexBody B = Functor::body(s2, Vector3r::Zero(), q2);
    // Closer until the bodies overlap by about 1 % of their size.
    for (factor = std::min(factor + 0.002, 1.0);; factor -= 0.0005) {
      placeAlong(A, B, u, factor);
      const auto r = solver.solve(A, B, B.pos - A.pos, false);
      if (r.touching && r.depth > 1e-3) break;
    }
    states.push_back(B);
  }
  Vector3r n = solver.solve(A, states[0], states[0].pos, false).normal, nOld = n;
  long long evaluations = 0;
  int touching = 0;
  const std::clock_t t0 = std::clock();
  for (int k = 1; k < kSteps; ++k) {
    const Vector3r p = n + nOld.cross(n).cross(n);
    const auto r = solver.solve(A, states[static_cast<std::size_t>(k)], p.normalized(), true);
    touching += r.touching ? 1 : 0;
    nOld = n;
    n = r.normal;
    evaluations += r.evaluations;
  }
  const std::clock_t t1 = std::clock();
  const double us = 1e6 * static_cast<double>(t1 - t0) / CLOCKS_PER_SEC / (kSteps - 1);
  std::printf(
      "poly-superellipsoid warm-started contact: %.3f us CPU, %.2f support-pair evaluations (%d of %d "
      "touching)\n",
      us, static_cast<double>(evaluations) / (kSteps - 1), touching, kSteps - 1);
  EXPECT_EQ(touching, kSteps - 1);
  RecordProperty("microseconds_per_contact", std::to_string(us));
}

}  // namespace
}  // namespace sudodem

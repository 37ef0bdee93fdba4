// SPDX-License-Identifier: GPL-3.0-or-later
// The common-normal search on box-like superquadrics (eps1 = eps2 = 0.1 cubes: nearly flat
// faces, sharp edges, a local minimum of f near every face normal) against the SDK's
// GJK/EPA on the same support functions (margins 0):
// - random overlapping poses: touching for both, the same depth and normal within the
//   tolerances stated below;
// - a contact followed step by step (warm-started) through overlapping poses is never
//   dropped where GJK/EPA finds an overlap, and agrees with it there;
// - the same input gives the same output, bit for bit;
// - every GJK/EPA call is counted;
// - a search that resumes EPA from the last step's polytope (solve's track, as the
//   functor passes it) agrees with a new GJK/EPA as closely, and deterministically.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>

#include "Ig2_Superquadrics_Superquadrics_SuperquadricsGeom.hpp"
#include "SuperquadricBody.hpp"
#include "Superquadrics.hpp"
#include "sudodem/ConvexContact.hpp"
#include "sudodem/Registrar.hpp"

namespace sudodem {
namespace {

constexpr double kR = 0.1;  // the benchmark's semi-axis (scenes/bench/superellipsoids-cubes-eps01.json)

Superquadrics cube() {
  return *sudodem::make<Superquadrics>(
      nlohmann::json{{"rx", kR}, {"ry", kR}, {"rz", kR}, {"eps1", 0.1}, {"eps2", 0.1}, {"isSphere", false}});
}

/// The solver as the pair functor sets it up (its GJK/EPA tolerance for box-like pairs); the
/// references below are convex::contact's default, tightly converged GJK/EPA.
CommonNormalSolver functorSolver() { return Ig2_Superquadrics_Superquadrics_SuperquadricsGeom{}.solver; }

convex::PlacedShape placed(const SuperquadricBody& b) {
  convex::PlacedShape p;
  p.shape = b.shape;
  p.pos = b.pos;
  p.R = b.R;
  p.size = b.reach;
  return p;
}

/// f(c) = h_A(c) + h_B(-c): the overlap of the projections on c.
double overlapAlong(const SuperquadricBody& A, const SuperquadricBody& B, const Vector3r& c) {
  Real h1, h2;
  A.support(c, h1, nullptr);
  B.support(-c, h2, nullptr);
  return h1 + h2;
}

Quaternionr randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  return Quaternionr(n(rng), n(rng), n(rng), n(rng)).normalized();
}

// Tolerances of the comparison. EPA stops when its polytope's nearest face is within its
// relative tolerance of the surface of A - B; its normal is then exact to about the square
// root of that on the rounded edges and corners, and the overlap along it exceeds the
// minimum by second order in the normal's error. The refined common normal's overlap never
// exceeds the overlap along EPA's normal (the refinement only descends), so:
// depth: |d - d_EPA| <= 1e-6 r; normal: within 1e-3 rad. (Measured: see the printed maxima.)
constexpr double kDepthTol = 1e-6 * kR;
constexpr double kNormalTol = 1e-3;

TEST(BlockyGjkSafety, RandomOverlappingCubesAgreeWithGjkEpa) {
  const auto s = cube();
  const CommonNormalSolver solver = functorSolver();
  CommonNormalSolver local;  // Newton alone: which poses have other local minima
  local.gjkForBlocky = false;
  std::mt19937_64 rng(101);
  std::uniform_real_distribution<double> ud(1.2 * kR, 2.4 * kR);
  std::normal_distribution<double> n(0, 1);
  int overlapping = 0, otherMinimum = 0;
  double maxDepthDiff = 0, maxAngle = 0;
  constexpr int kPoses = 300;
  for (int trial = 0; trial < kPoses; ++trial) {
    const Vector3r u = Vector3r(n(rng), n(rng), n(rng)).normalized();
    const auto A = SuperquadricBody::superquadric(s, Vector3r(0.3, -0.2, 0.5), randomRotation(rng));
    const auto B = SuperquadricBody::superquadric(s, A.pos + ud(rng) * u, randomRotation(rng));
    convex::WarmStart ws;
    const convex::Result g = convex::contact(placed(A), placed(B), ws);
    const auto r = solver.solve(A, B, B.pos - A.pos, false);
    SCOPED_TRACE(testing::Message() << "trial " << trial << " EPA depth " << g.depth << " depth " << r.depth
                                    << " stage " << r.stage);
    // Poses within GJK's own resolution of touching are not compared.
    if (std::abs(g.depth) < 1e-9 * kR) continue;
    ASSERT_EQ(r.touching, g.touching);
    if (!g.touching) continue;
    ++overlapping;
    // The depth is f at the normal (to rounding; Newton's last step updates f by its model).
    EXPECT_NEAR(r.depth, overlapAlong(A, B, r.normal), 1e-12 * kR);
    EXPECT_NEAR(r.depth, g.depth, kDepthTol);
    // Never above the overlap along the reference's normal by more than the search's own
    // GJK/EPA tolerance (it answers with an overlap within that of its proven bound).
    EXPECT_LE(r.depth, overlapAlong(A, B, g.normal) + solver.blockyTolerances.relative * A.reach + 1e-14);
    const double angle = std::acos(std::clamp(r.normal.dot(g.normal), -1.0, 1.0));
    EXPECT_LT(angle, kNormalTol);
    maxDepthDiff = std::max(maxDepthDiff, std::abs(r.depth - g.depth));
    maxAngle = std::max(maxAngle, angle);
    // The contact points: each body's support point along the normal, on its surface, their
    // distance along the normal the depth. (Where a flat face touches, any point of the face
    // is a support point: the tangential position is not compared with EPA's witnesses.)
    EXPECT_NEAR(A.inside(r.point1), 1.0, 1e-6);
    EXPECT_NEAR(B.inside(r.point2), 1.0, 1e-6);
    // (Newton's last step moves the points along their derivatives and f by its quadratic
    // model: they agree to the second-order remainder, measured up to 1.6e-13 m.)
    EXPECT_NEAR(r.normal.dot(r.point1 - r.point2), r.depth, 1e-10 * kR);
    // Newton from the bodies' face normals: a deeper local minimum found from any of them.
    bool deeper = false;
    for (const SuperquadricBody* body : {&A, &B}) {
      for (int k = 0; k < 6 && !deeper; ++k) {
        const Vector3r dir = body->R * ((k % 2 == 0 ? 1.0 : -1.0) * Vector3r::Unit(k / 2));
        if (dir.dot(B.pos - A.pos) <= 0) continue;
        const auto l = local.solve(A, B, dir, true);
        deeper = l.touching && l.depth > r.depth + 1e-3 * kR;
      }
    }
    if (deeper) ++otherMinimum;
  }
  std::printf(
      "eps 0.1 cubes: %d of %d poses overlapping, %d with a local minimum 1e-3 r deeper than EPA's; "
      "max |depth - EPA| %.3g m, max angle to EPA's normal %.3g rad\n",
      overlapping, kPoses, otherMinimum, maxDepthDiff, maxAngle);
  EXPECT_GE(overlapping, kPoses / 2);
  // The poses do exercise several local minima.
  EXPECT_GE(otherMinimum, 5);
  EXPECT_EQ(solver.counters.gjkBlocky.load(), kPoses);  // every search counted
}

TEST(BlockyGjkSafety, FollowedContactIsNeverDropped) {
  // B turns by 2e-3 rad and moves around A per step, mostly overlapping it; each
  // step's search starts from the previous normal, as the functor's does.
  const auto s = cube();
  const CommonNormalSolver solver = functorSolver();
  std::mt19937_64 rng(7);
  const auto A = SuperquadricBody::superquadric(s, Vector3r::Zero(), randomRotation(rng));
  Quaternionr q2 = randomRotation(rng);
  Vector3r u = Vector3r(0.2, -0.5, 0.8).normalized();
  const Quaternionr dq(AngleAxisr(2e-3, Vector3r(0.3, 0.8, -0.5).normalized()));
  const Quaternionr du(AngleAxisr(2e-3, Vector3r(-0.6, 0.2, 0.7).normalized()));
  Vector3r normal = u;
  bool haveNormal = false;
  int compared = 0, dropped = 0;
  double maxDepthDiff = 0, maxAngle = 0;
  constexpr int kSteps = 1500;
  for (int k = 0; k < kSteps; ++k) {
    q2 = (dq * q2).normalized();
    u = du * u;
    auto B = SuperquadricBody::superquadric(s, Vector3r::Zero(), q2);
    // Along u, 0.3 r closer than touching of the projections on u (the bodies overlap in most
    // poses; the smallest overlap is in another direction).
    B.pos = (overlapAlong(A, B, u) - 0.3 * kR) * u;
    convex::WarmStart ws;
    const convex::Result g = convex::contact(placed(A), placed(B), ws);
    const auto r = haveNormal ? solver.solve(A, B, normal, true) : solver.solve(A, B, B.pos, false);
    SCOPED_TRACE(testing::Message() << "step " << k << " EPA depth " << g.depth << " depth " << r.depth << " stage "
                                    << r.stage);
    if (g.touching && g.depth > 1e-9 * kR && !r.touching) ++dropped;
    EXPECT_EQ(r.touching, g.touching);
    if (!r.touching || !g.touching) {
      haveNormal = false;
      continue;
    }
    normal = r.normal;
    haveNormal = true;
    // Box-like contacts take EPA's (global) minimum every step, also when warm-started: the
    // same depth and normal as GJK/EPA.
    ++compared;
    EXPECT_NEAR(r.depth, g.depth, kDepthTol);
    const double angle = std::acos(std::clamp(r.normal.dot(g.normal), -1.0, 1.0));
    EXPECT_LT(angle, kNormalTol);
    maxAngle = std::max(maxAngle, angle);
    maxDepthDiff = std::max(maxDepthDiff, std::abs(r.depth - g.depth));
  }
  std::printf(
      "followed eps 0.1 contact: %d of %d steps touching, %d dropped; max |depth - EPA| %.3g m, "
      "max angle %.3g rad; GJK/EPA %lld, EPA refined %lld, unrefined %lld\n",
      compared, kSteps, dropped, maxDepthDiff, maxAngle, static_cast<long long>(solver.counters.gjkBlocky.load()),
      static_cast<long long>(solver.counters.epaRefined.load()),
      static_cast<long long>(solver.counters.epaUnrefined.load()));
  EXPECT_EQ(dropped, 0);
  EXPECT_GE(compared, kSteps / 2);
}

TEST(BlockyGjkSafety, SameInputSameOutput) {
  const auto s = cube();
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector3r u = Vector3r(n(rng), n(rng), n(rng)).normalized();
    const auto A = SuperquadricBody::superquadric(s, Vector3r::Zero(), randomRotation(rng));
    const auto B = SuperquadricBody::superquadric(s, 1.6 * kR * u, randomRotation(rng));
    const CommonNormalSolver first = functorSolver(), second = functorSolver();
    const auto a = first.solve(A, B, B.pos, false);
    const auto b = second.solve(A, B, B.pos, false);
    const auto c = first.solve(A, B, B.pos, false);  // the same solver again (its counters moved on)
    for (const auto* x : {&b, &c}) {
      EXPECT_EQ(a.touching, x->touching);
      EXPECT_EQ(a.depth, x->depth);
      EXPECT_EQ(a.normal, x->normal);
      EXPECT_EQ(a.point1, x->point1);
      EXPECT_EQ(a.point2, x->point2);
      EXPECT_EQ(a.stage, x->stage);
    }
    // Warm-started from the cold result: the same again.
    const auto w1 = first.solve(A, B, a.normal, true), w2 = second.solve(A, B, a.normal, true);
    EXPECT_EQ(w1.depth, w2.depth);
    EXPECT_EQ(w1.normal, w2.normal);
  }
}

// A pose near the given one: B turned by `turn` about a random axis and moved by `shift`.
SuperquadricBody nearby(const SuperquadricBody& B, const Superquadrics& s, std::mt19937_64& rng, double turn,
                        double shift) {
  std::normal_distribution<double> n(0, 1);
  const Vector3r axis = Vector3r(n(rng), n(rng), n(rng)).normalized();
  const Vector3r dir = Vector3r(n(rng), n(rng), n(rng)).normalized();
  SuperquadricBody C =
      SuperquadricBody::superquadric(s, B.pos + shift * dir, Quaternionr(AngleAxisr(turn, axis)) * Quaternionr(B.R));
  return C;
}

TEST(BlockyGjkSafety, ResumedPolytopeAgreesWithGjkEpa) {
  // Random overlapping poses; each search resumes from the polytope of a search at a pose a
  // step away (B turned by 2e-3 rad and moved by 1e-3 r, more than the benchmark's bodies
  // move per step), as a followed contact does. Tolerances as above.
  const auto s = cube();
  const CommonNormalSolver solver = functorSolver();
  std::mt19937_64 rng(202);
  std::uniform_real_distribution<double> ud(1.2 * kR, 2.4 * kR);
  std::normal_distribution<double> n(0, 1);
#if defined(__SANITIZE_ADDRESS__)
  constexpr int kPoses = 60;
#else
  constexpr int kPoses = 300;
#endif
  int overlapping = 0, resumed = 0;
  double maxDepthDiff = 0, maxAngle = 0, warmSeconds = 0, coldSeconds = 0;
  for (int trial = 0; trial < kPoses; ++trial) {
    const Vector3r u = Vector3r(n(rng), n(rng), n(rng)).normalized();
    const auto A = SuperquadricBody::superquadric(s, Vector3r(0.3, -0.2, 0.5), randomRotation(rng));
    const auto B = SuperquadricBody::superquadric(s, A.pos + ud(rng) * u, randomRotation(rng));
    const auto before = nearby(B, s, rng, 2e-3, 1e-3 * kR);
    convex::EpaCache track;
    const auto r0 = solver.solve(A, before, before.pos - A.pos, false, &track);
    convex::WarmStart ws;
    const convex::Result g = convex::contact(placed(A), placed(B), ws);
    const convex::EpaCache kept = track;
    const auto r = solver.solve(A, B, r0.normal, r0.touching, &track);
    {
      // Per-contact cost, warm (resumed) and cold (new GJK/EPA), CPU time of 20 repetitions.
#if defined(__SANITIZE_ADDRESS__)
      constexpr int kRep = 1;
#else
      constexpr int kRep = 20;
#endif
      const std::clock_t t0 = std::clock();
      for (int k = 0; k < kRep; ++k) {
        convex::EpaCache t = kept;
        (void)solver.solve(A, B, r0.normal, r0.touching, &t);
      }
      const std::clock_t t1 = std::clock();
      for (int k = 0; k < kRep; ++k) (void)solver.solve(A, B, r0.normal, r0.touching);
      const std::clock_t t2 = std::clock();
      warmSeconds += static_cast<double>(t1 - t0) / CLOCKS_PER_SEC / kRep;
      coldSeconds += static_cast<double>(t2 - t1) / CLOCKS_PER_SEC / kRep;
    }
    SCOPED_TRACE(testing::Message() << "trial " << trial << " EPA depth " << g.depth << " depth " << r.depth
                                    << " stage " << r.stage);
    if (std::abs(g.depth) < 1e-9 * kR) continue;
    ASSERT_EQ(r.touching, g.touching);
    if (!g.touching) continue;
    ++overlapping;
    if (r.stage == 4) ++resumed;
    EXPECT_NEAR(r.depth, overlapAlong(A, B, r.normal), 1e-12 * kR);
    EXPECT_NEAR(r.depth, g.depth, kDepthTol);
    const double angle = std::acos(std::clamp(r.normal.dot(g.normal), -1.0, 1.0));
    EXPECT_LT(angle, kNormalTol);
    maxDepthDiff = std::max(maxDepthDiff, std::abs(r.depth - g.depth));
    maxAngle = std::max(maxAngle, angle);
  }
  std::printf(
      "resumed EPA, eps 0.1 cubes: %d of %d poses overlapping, %d resumed from the nearby pose's polytope; "
      "max |depth - EPA| %.3g m, max angle to EPA's normal %.3g rad\n",
      overlapping, kPoses, resumed, maxDepthDiff, maxAngle);
  std::printf("per contact (CPU, incl. the copy of the polytope): resumed %.3g us, new GJK/EPA %.3g us\n",
              1e6 * warmSeconds / kPoses, 1e6 * coldSeconds / kPoses);
  EXPECT_GE(overlapping, kPoses / 2);
  // Most searches do resume (the rest start over, as counted).
  EXPECT_GE(resumed, overlapping / 2);
}

TEST(BlockyGjkSafety, FollowedContactWithPolytopeAgrees) {
  // The followed contact of FollowedContactIsNeverDropped, with the polytope kept between
  // the steps as the functor keeps it.
  const auto s = cube();
  const CommonNormalSolver solver = functorSolver();
  std::mt19937_64 rng(7);
  const auto A = SuperquadricBody::superquadric(s, Vector3r::Zero(), randomRotation(rng));
  Quaternionr q2 = randomRotation(rng);
  Vector3r u = Vector3r(0.2, -0.5, 0.8).normalized();
  const Quaternionr dq(AngleAxisr(2e-3, Vector3r(0.3, 0.8, -0.5).normalized()));
  const Quaternionr du(AngleAxisr(2e-3, Vector3r(-0.6, 0.2, 0.7).normalized()));
  Vector3r normal = u;
  bool haveNormal = false;
  convex::EpaCache track;
  int compared = 0, dropped = 0, resumed = 0;
  double maxDepthDiff = 0, maxAngle = 0;
#if defined(__SANITIZE_ADDRESS__)
  constexpr int kSteps = 300;
#else
  constexpr int kSteps = 1500;
#endif
  for (int k = 0; k < kSteps; ++k) {
    q2 = (dq * q2).normalized();
    u = du * u;
    auto B = SuperquadricBody::superquadric(s, Vector3r::Zero(), q2);
    B.pos = (overlapAlong(A, B, u) - 0.3 * kR) * u;
    convex::WarmStart ws;
    const convex::Result g = convex::contact(placed(A), placed(B), ws);
    if (!haveNormal) track.clear();  // a new contact has no polytope
    const auto r = haveNormal ? solver.solve(A, B, normal, true, &track) : solver.solve(A, B, B.pos, false, &track);
    SCOPED_TRACE(testing::Message() << "step " << k << " EPA depth " << g.depth << " depth " << r.depth << " stage "
                                    << r.stage);
    if (g.touching && g.depth > 1e-9 * kR && !r.touching) ++dropped;
    EXPECT_EQ(r.touching, g.touching);
    if (!r.touching || !g.touching) {
      haveNormal = false;
      continue;
    }
    normal = r.normal;
    haveNormal = true;
    ++compared;
    if (r.stage == 4) ++resumed;
    EXPECT_NEAR(r.depth, g.depth, kDepthTol);
    const double angle = std::acos(std::clamp(r.normal.dot(g.normal), -1.0, 1.0));
    EXPECT_LT(angle, kNormalTol);
    maxAngle = std::max(maxAngle, angle);
    maxDepthDiff = std::max(maxDepthDiff, std::abs(r.depth - g.depth));
  }
  std::printf(
      "followed eps 0.1 contact with its polytope: %d of %d steps touching, %d resumed, %d dropped; "
      "max |depth - EPA| %.3g m, max angle %.3g rad\n",
      compared, kSteps, resumed, dropped, maxDepthDiff, maxAngle);
  EXPECT_EQ(dropped, 0);
  EXPECT_GE(compared, kSteps / 2);
  EXPECT_GE(resumed, compared / 2);
}

TEST(BlockyGjkSafety, ResumedSameInputSameOutput) {
  const auto s = cube();
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 30; ++trial) {
    const Vector3r u = Vector3r(n(rng), n(rng), n(rng)).normalized();
    const auto A = SuperquadricBody::superquadric(s, Vector3r::Zero(), randomRotation(rng));
    const auto B = SuperquadricBody::superquadric(s, 1.6 * kR * u, randomRotation(rng));
    const auto B2 = nearby(B, s, rng, 1e-3, 1e-4 * kR);
    const CommonNormalSolver first = functorSolver(), second = functorSolver();
    convex::EpaCache t1;
    const auto a = first.solve(A, B, B.pos, false, &t1);
    convex::EpaCache t2 = t1;
    const auto w1 = first.solve(A, B2, a.normal, true, &t1);
    const auto w2 = second.solve(A, B2, a.normal, true, &t2);
    EXPECT_EQ(w1.touching, w2.touching);
    EXPECT_EQ(w1.depth, w2.depth);
    EXPECT_EQ(w1.normal, w2.normal);
    EXPECT_EQ(w1.point1, w2.point1);
    EXPECT_EQ(w1.stage, w2.stage);
    EXPECT_EQ(t1.local1, t2.local1);
    EXPECT_EQ(t1.faces, t2.faces);
  }
}

}  // namespace
}  // namespace sudodem

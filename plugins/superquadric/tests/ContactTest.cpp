// SPDX-License-Identifier: GPL-3.0-or-later
// The common-normal contact search against exact configurations and brute force:
// - two identical superquadrics along a principal axis: normal, depth and contact point exact;
// - swapping the bodies reverses the normal and keeps depth and contact point;
// - random pairs (eps in [0.1, 2], aspect ratio up to 5, random orientations, near touching):
//   touching exactly when a dense direction search finds no separating direction, and the
//   depth equals the brute-force minimum overlap;
// - the CPU cost of a warm-started and of a cold contact search (printed; the target is 1
//   microsecond for a warm one).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <numbers>
#include <random>

#include "Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys.hpp"
#include "SuperquadricBody.hpp"
#include "Superquadrics.hpp"
#include "SuperquadricsMat.hpp"
#include "SuperquadricsPhys.hpp"
#include "sudodem/PlaneShape.hpp"
#include "sudodem/Registrar.hpp"
#include "sudodem/SphereShape.hpp"

namespace sudodem {
namespace {

Superquadrics make(double rx, double ry, double rz, double e1, double e2) {
  return *sudodem::make<Superquadrics>(
      nlohmann::json{{"rx", rx}, {"ry", ry}, {"rz", rz}, {"eps1", e1}, {"eps2", e2}, {"isSphere", false}});
}

TEST(CommonNormal, IdenticalBodiesAlongPrincipalAxesAreExact) {
  const CommonNormalSolver solver;
  for (double e : {0.1, 0.5, 1.0, 1.5, 2.0}) {
    const auto s = make(0.3, 0.2, 0.1, e, 2.1 - e);
    const Vector3r semi(0.3, 0.2, 0.1);
    for (int axis = 0; axis < 3; ++axis) {
      const double overlap = 0.01 * semi[axis];
      Vector3r x2 = Vector3r(1, 2, 3);
      x2[axis] += 2 * semi[axis] - overlap;
      const auto A = SuperquadricBody::superquadric(s, Vector3r(1, 2, 3), Quaternionr::Identity());
      const auto B = SuperquadricBody::superquadric(s, x2, Quaternionr::Identity());
      const auto r = solver.solve(A, B, x2 - Vector3r(1, 2, 3), false);
      SCOPED_TRACE(testing::Message() << "eps " << e << " axis " << axis);
      ASSERT_TRUE(r.touching);
      // Exact up to rounding of the coordinates (1e-12 m for bodies of size 0.3 m at 3 m).
      EXPECT_NEAR((r.normal - Vector3r::Unit(axis)).norm(), 0, 1e-12);
      EXPECT_NEAR(r.depth, overlap, 1e-12);
      EXPECT_NEAR((0.5 * (r.point1 + r.point2) - 0.5 * (Vector3r(1, 2, 3) + x2)).norm(), 0, 1e-12);
    }
  }
}

/// Brute force: the minimum over directions of f(c) = h_A(c) + h_B(-c), from 6000 Fibonacci
/// directions, each of the 12 best refined by a shrinking pattern search on the sphere.
double bruteMinOverlap(const SuperquadricBody& A, const SuperquadricBody& B, Vector3r* argmin = nullptr) {
  auto f = [&](const Vector3r& c) {
    Real h1, h2;
    A.support(c, h1, nullptr);
    B.support(-c, h2, nullptr);
    return h1 + h2;
  };
  constexpr int N = 6000;
  std::vector<std::pair<double, Vector3r>> v;
  v.reserve(N);
  const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
  for (int i = 0; i < N; ++i) {
    const double z = 1 - 2 * (i + 0.5) / N, r = std::sqrt(1 - z * z), phi = golden * i;
    const Vector3r c(r * std::cos(phi), r * std::sin(phi), z);
    v.emplace_back(f(c), c);
  }
  std::partial_sort(v.begin(), v.begin() + 12, v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  double best = 1e300;
  for (int k = 0; k < 12; ++k) {
    Vector3r c = v[static_cast<std::size_t>(k)].second;
    double fc = v[static_cast<std::size_t>(k)].first;
    const Vector3r a = std::abs(c.x()) < 0.6 ? Vector3r::UnitX() : Vector3r::UnitY();
    for (double step = 0.05; step > 1e-12; step *= 0.5) {
      bool moved = true;
      for (int moves = 0; moved && moves < 64; ++moves) {
        moved = false;
        const Vector3r t1 = (a - a.dot(c) * c).normalized(), t2 = c.cross(t1);
        for (const Vector3r& d : {t1, Vector3r(-t1), t2, Vector3r(-t2), Vector3r((t1 + t2) / std::sqrt(2.0)),
                                  Vector3r((t1 - t2) / std::sqrt(2.0)), Vector3r((-t1 + t2) / std::sqrt(2.0)),
                                  Vector3r((-t1 - t2) / std::sqrt(2.0))}) {
          const Vector3r cn = (c + step * d).normalized();
          const double fn = f(cn);
          if (fn < fc) {
            fc = fn;
            c = cn;
            moved = true;
          }
        }
      }
    }
    if (fc < best) {
      best = fc;
      if (argmin) *argmin = c;
    }
  }
  return best;
}

TEST(CommonNormal, SwappingTheBodiesReversesTheNormal) {
  const CommonNormalSolver solver;
  const auto s1 = make(0.3, 0.15, 0.1, 0.6, 1.3), s2 = make(0.2, 0.2, 0.08, 1.5, 0.7);
  const Quaternionr q1 = Quaternionr(0.9, 0.1, -0.3, 0.2).normalized(),
                    q2 = Quaternionr(0.2, 0.7, 0.1, -0.4).normalized();
  const Vector3r x1(0, 0, 0), x2(0.3, 0.12, 0.05);
  const auto A = SuperquadricBody::superquadric(s1, x1, q1), B = SuperquadricBody::superquadric(s2, x2, q2);
  const auto r12 = solver.solve(A, B, x2 - x1, false), r21 = solver.solve(B, A, x1 - x2, false);
  ASSERT_TRUE(r12.touching);
  ASSERT_TRUE(r21.touching);
  // The same optimum from the other side: agreement to the solver's tolerance (1e-9).
  EXPECT_NEAR((r12.normal + r21.normal).norm(), 0, 1e-9);
  EXPECT_NEAR(r12.depth, r21.depth, 1e-9);
  EXPECT_NEAR((r12.point1 - r21.point2).norm(), 0, 1e-9);
  EXPECT_NEAR((r12.point2 - r21.point1).norm(), 0, 1e-9);
}

// Fewer random pairs under AddressSanitizer: the sanitized build runs the same checks, only
// on a smaller sample (each pair is compared with a brute-force search).
#if defined(__SANITIZE_ADDRESS__)
constexpr int kRandomPairs = 24;
#else
constexpr int kRandomPairs = 400;
#endif

TEST(CommonNormal, NeitherMissesNorInventsContacts) {
  const CommonNormalSolver solver;
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> ue(0.1, 2), ur(0.2, 1), un(-1, 1), uf(0.75, 1.02);
  int touching = 0, separated = 0, ambiguous = 0, fallbacks = 0, deeperLocal = 0;
  for (int trial = 0; trial < kRandomPairs; ++trial) {
    const auto s1 = make(1, ur(rng), ur(rng), ue(rng), ue(rng));
    const auto s2 = make(ur(rng), 1, ur(rng), ue(rng), ue(rng));
    const Quaternionr q1 = Quaternionr(un(rng), un(rng), un(rng), un(rng)).normalized();
    const Quaternionr q2 = Quaternionr(un(rng), un(rng), un(rng), un(rng)).normalized();
    const Vector3r u = Vector3r(un(rng), un(rng), un(rng)).normalized();
    auto A = SuperquadricBody::superquadric(s1, Vector3r::Zero(), q1);
    auto B = SuperquadricBody::superquadric(s2, Vector3r::Zero(), q2);
    // Place B along u where the projections on u just touch, times a factor near 1.
    Real ha, hb;
    A.support(u, ha, nullptr);
    B.support(-u, hb, nullptr);
    B.pos = uf(rng) * (ha + hb) * u;
    const double brute = bruteMinOverlap(A, B);
    const auto r = solver.solve(A, B, B.pos, false);
    if (r.fallback) ++fallbacks;
    SCOPED_TRACE(testing::Message() << "trial " << trial << " brute " << brute << " depth " << r.depth << " eps "
                                    << s1.eps1 << " " << s1.eps2 << " " << s2.eps1 << " " << s2.eps2 << " it "
                                    << r.iterations << " fb " << r.fallback << " stage " << r.stage);
    // Closer than 1e-7 (of sizes ~1) is within the brute force's own resolution: skipped.
    if (std::abs(brute) < 1e-7) {
      ++ambiguous;
      continue;
    }
    if (brute < 0) {
      ++separated;
      EXPECT_FALSE(r.touching);
    } else {
      ++touching;
      EXPECT_TRUE(r.touching);
      // The depth is the overlap of the projections on the normal (recomputed, 1e-12), the
      // chord between the support points is parallel to the normal (a common normal, 1e-9),
      // and it is the brute-force minimum (an upper bound of the true one) unless another
      // local minimum was found; a solver depth below the brute-force value is a better
      // minimum than the brute force's pattern search reached.
      Real h1, h2;
      A.support(r.normal, h1, nullptr);
      B.support(-r.normal, h2, nullptr);
      EXPECT_NEAR(r.depth, h1 + h2, 1e-12);
      // Local optimality of the normal: turning it by 1e-6 rad in 8 tangent directions never
      // lowers the overlap by more than 1e-6 of the depth plus rounding (1e-13). (The relative
      // part is for exponents near 0.1, whose minima can sit on near-kinks of f where the
      // search stops within that margin; smooth cases are optimal to rounding.) (The chord p1 - p2 is parallel to
      // the normal at a smooth optimum; on the flat faces of blocky shapes the support points
      // are ill-conditioned while the normal and depth are not, so optimality is tested.)
      const Vector3r a = std::abs(r.normal.x()) < 0.6 ? Vector3r::UnitX() : Vector3r::UnitY();
      const Vector3r t1 = (a - a.dot(r.normal) * r.normal).normalized(), t2 = r.normal.cross(t1);
      for (int k = 0; k < 8; ++k) {
        const double ang = k * std::numbers::pi / 4;
        const Vector3r cn = (r.normal + 1e-6 * (std::cos(ang) * t1 + std::sin(ang) * t2)).normalized();
        A.support(cn, h1, nullptr);
        B.support(-cn, h2, nullptr);
        EXPECT_GE(h1 + h2, r.depth - 1e-6 * r.depth - 1e-13);
      }
      if (r.depth > brute + 1e-7) ++deeperLocal;
    }
  }
  std::printf("random pairs: %d touching, %d separated, %d ambiguous; %d fallbacks, %d deeper local minima\n", touching,
              separated, ambiguous, fallbacks, deeperLocal);
  // Both outcomes well represented (400 pairs: > 50 each), and few deeper local minima.
  EXPECT_GT(touching, kRandomPairs / 8);
  EXPECT_GT(separated, kRandomPairs / 8);
  EXPECT_LE(deeperLocal, std::max(1, touching / 20));
}

TEST(CommonNormal, TheSdkBodyGivesTheSameContactsAsTheSuperquadricBody) {
  // The SDK's ConvexBody reads the shapes through the ConvexShape interface, one support
  // point at a time; SuperquadricBody evaluates two superquadrics together without virtual
  // calls. Superquadrics::supportPointPair gives the results of two calls, so both bodies
  // must give the same contact, bit for bit, cold and warm (random pairs near touching).
  const CommonNormalSolver solver;
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> ue(0.1, 2), ur(0.2, 1), un(-1, 1), uf(0.9, 1.0);
  int touching = 0;
  for (int trial = 0; trial < kRandomPairs / 4; ++trial) {
    const auto s1 = make(1, ur(rng), ur(rng), ue(rng), ue(rng));
    const auto s2 = make(ur(rng), 1, ur(rng), ue(rng), ue(rng));
    const Quaternionr q1 = Quaternionr(un(rng), un(rng), un(rng), un(rng)).normalized();
    const Quaternionr q2 = Quaternionr(un(rng), un(rng), un(rng), un(rng)).normalized();
    const Vector3r u = Vector3r(un(rng), un(rng), un(rng)).normalized();
    auto A = SuperquadricBody::superquadric(s1, Vector3r(0.1, 0.2, 0.3), q1);
    auto B = SuperquadricBody::superquadric(s2, Vector3r::Zero(), q2);
    Real ha, hb;
    A.support(u, ha, nullptr);
    B.support(-u, hb, nullptr);
    B.pos = A.pos + uf(rng) * (ha - u.dot(A.pos) + hb) * u;
    ConvexBody a = ConvexBody::placed(s1, A.pos, q1), b = ConvexBody::placed(s2, B.pos, q2);
    a.blocky = A.blocky;
    a.smooth = A.smooth;
    b.blocky = B.blocky;
    b.smooth = B.smooth;
    const Vector3r guess = (B.pos - A.pos + 0.1 * Vector3r(un(rng), un(rng), un(rng))).normalized();
    for (const bool warm : {false, true}) {
      const auto r1 = solver.solve(A, B, guess, warm), r2 = solver.solve(a, b, guess, warm);
      SCOPED_TRACE(testing::Message() << "trial " << trial << " warm " << warm);
      EXPECT_EQ(r1.touching, r2.touching);
      EXPECT_EQ(r1.depth, r2.depth);
      EXPECT_EQ(r1.normal, r2.normal);
      EXPECT_EQ(r1.point1, r2.point1);
      EXPECT_EQ(r1.point2, r2.point2);
      EXPECT_EQ(r1.evaluations, r2.evaluations);
      EXPECT_EQ(r1.stage, r2.stage);
      touching += r1.touching ? 1 : 0;
    }
  }
  EXPECT_GT(touching, kRandomPairs / 8);  // most pairs overlap (factor 0.9 to 1)
}

TEST(CommonNormal, BlockyPairsFindTheShallowestCommonNormal) {
  // Exponents below 0.3 make nearly flat faces: f has a local minimum near every face
  // normal, and a search from the centre line alone can settle on a deeper one (the depth
  // then overstates the overlap, by 16 % in one case; here by 0.45 % and 2 % in 2 of 118
  // pairs before the check of other minima). A new contact must find the smallest overlap:
  // the brute-force minimum to 1e-3 of it (where Newton stalls on the near-kinks of these
  // exponents the derivative-free search ends within a few 1e-4; another local minimum
  // differs by more) plus the brute force's resolution (1e-7 of sizes ~1).
  const CommonNormalSolver solver;
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> ue(0.1, 0.3), ur(0.2, 1), un(-1, 1), uf(0.75, 1.0);
  int touching = 0, deeper = 0;
  const int pairs = kRandomPairs / 2;
  for (int trial = 0; trial < pairs; ++trial) {
    const auto s1 = make(1, ur(rng), ur(rng), ue(rng), ue(rng));
    const auto s2 = make(ur(rng), 1, ur(rng), ue(rng), ue(rng));
    const Quaternionr q1 = Quaternionr(un(rng), un(rng), un(rng), un(rng)).normalized();
    const Quaternionr q2 = Quaternionr(un(rng), un(rng), un(rng), un(rng)).normalized();
    const Vector3r u = Vector3r(un(rng), un(rng), un(rng)).normalized();
    auto A = SuperquadricBody::superquadric(s1, Vector3r::Zero(), q1);
    auto B = SuperquadricBody::superquadric(s2, Vector3r::Zero(), q2);
    Real ha, hb;
    A.support(u, ha, nullptr);
    B.support(-u, hb, nullptr);
    B.pos = uf(rng) * (ha + hb) * u;
    const double brute = bruteMinOverlap(A, B);
    if (brute < 1e-7) continue;  // separated or within the brute force's resolution
    const auto r = solver.solve(A, B, B.pos, false);
    ++touching;
    SCOPED_TRACE(testing::Message() << "trial " << trial << " brute " << brute << " depth " << r.depth << " stage "
                                    << r.stage << " fallback " << r.fallback);
    EXPECT_TRUE(r.touching);
    EXPECT_LE(r.depth, brute * (1 + 1e-3) + 1e-7);
    if (r.depth > brute * (1 + 1e-3) + 1e-7) ++deeper;
  }
  std::printf("blocky pairs: %d touching, %d deeper local minima\n", touching, deeper);
  // Enough touching pairs for the test to mean something (118 of 200; 7 of 12 in the
  // shortened sanitizer run).
  EXPECT_GE(touching, pairs / 3);
}

TEST(CommonNormal, WarmStartedContactCost) {
  // Two bodies in contact; B turns by 1e-4 rad per step and moves around A, staying in
  // contact, and each step's search starts from the previous normal. Reports the mean cost.
  CommonNormalSolver solver;
  const auto s1 = make(0.1, 0.07, 0.05, 0.8, 1.3), s2 = make(0.1, 0.05, 0.06, 1.4, 0.9);
  Quaternionr q2 = Quaternionr(0.3, 0.5, -0.2, 0.6).normalized();
  const Quaternionr q1 = Quaternionr(0.8, 0.1, 0.4, -0.2).normalized();
  const auto A = SuperquadricBody::superquadric(s1, Vector3r::Zero(), q1);
  Vector3r u = Vector3r(0.3, 0.5, 0.8).normalized();
  // The sanitized build runs the same checks over fewer steps (its timing means nothing).
#if defined(__SANITIZE_ADDRESS__)
  constexpr int kSteps = 1000;
#else
  constexpr int kSteps = 20000;
#endif
  std::vector<SuperquadricBody> states;
  std::vector<char> cold;
  states.reserve(kSteps);
  const Quaternionr dq(AngleAxisr(1e-4, Vector3r(0.2, 0.9, -0.4).normalized()));
  const Quaternionr du(AngleAxisr(1e-4, Vector3r(0.7, -0.1, 0.3).normalized()));
  double factor = 1;
  for (int k = 0; k < kSteps; ++k) {
    q2 = (dq * q2).normalized();
    u = du * u;
    auto B = SuperquadricBody::superquadric(s2, Vector3r::Zero(), q2);
    Real ha, hb;
    A.support(u, ha, nullptr);
    B.support(-u, hb, nullptr);
    // Closer until the bodies overlap by about 1 % of their size.
    for (factor = std::min(factor + 0.002, 1.0);; factor -= 0.0005) {
      B.pos = factor * (ha + hb) * u;
      const auto r = solver.solve(A, B, B.pos, false);
      if (r.touching && r.depth > 1e-3) break;
    }
    states.push_back(B);
    cold.push_back(solver.solve(A, B, B.pos, false).touching ? 1 : 0);
  }
  Vector3r n = solver.solve(A, states[0], states[0].pos, false).normal, nOld = n;
  long long iterations = 0, evaluations = 0;
  int disagree = 0, touching = 0;
  // CPU time of the process (the test machine is shared: wall time would count others).
  const std::clock_t t0 = std::clock();
  for (int k = 1; k < kSteps; ++k) {
    // The functors' warm start: the normal turned once more by its last step's rotation.
    const Vector3r p = n + nOld.cross(n).cross(n);
    const auto r = solver.solve(A, states[static_cast<std::size_t>(k)], p.normalized(), true);
    if (r.touching != (cold[static_cast<std::size_t>(k)] != 0)) ++disagree;
    touching += r.touching ? 1 : 0;
    nOld = n;
    n = r.normal;
    iterations += r.iterations;
    evaluations += r.evaluations;
  }
  const std::clock_t t1 = std::clock();
  long long coldEvaluations = 0;
  for (int k = 1; k < kSteps; ++k) {
    const auto& B = states[static_cast<std::size_t>(k)];
    coldEvaluations += solver.solve(A, B, B.pos, false).evaluations;
  }
  const std::clock_t t2 = std::clock();
  const double us = 1e6 * static_cast<double>(t1 - t0) / CLOCKS_PER_SEC / (kSteps - 1);
  const double coldUs = 1e6 * static_cast<double>(t2 - t1) / CLOCKS_PER_SEC / (kSteps - 1);
  std::printf(
      "warm-started contact: %.3f us CPU, %.2f Newton iterations, %.2f support-pair evaluations (%d of %d "
      "touching); cold (from the centre line): %.3f us, %.2f evaluations\n",
      us, static_cast<double>(iterations) / (kSteps - 1), static_cast<double>(evaluations) / (kSteps - 1), touching,
      kSteps - 1, coldUs, static_cast<double>(coldEvaluations) / (kSteps - 1));
  EXPECT_EQ(disagree, 0);  // warm and cold searches agree on every state
  EXPECT_EQ(touching, kSteps - 1);
  // Converged: the chord between the support points is parallel to the normal (1e-9 rad).
  const auto r = solver.solve(A, states.back(), n, true);
  const Vector3r chord = r.point1 - r.point2;
  EXPECT_LT((chord - chord.dot(r.normal) * r.normal).norm(), 1e-9 * chord.norm() + 1e-15);
  // The cost is measured, not asserted (sanitized or loaded builds are many times slower):
  // it is printed and recorded as a test property.
  RecordProperty("microseconds_per_contact", std::to_string(us));
  RecordProperty("microseconds_per_cold_contact", std::to_string(coldUs));
}

TEST(CommonNormal, SphereAgainstSuperquadricIsExact) {
  // Sphere (r = 0.05) on the z axis of a superquadric (rz = 0.1) overlapping by 1 mm: normal
  // e_z, depth 1e-3, contact point midway (rounding, 1e-12).
  const CommonNormalSolver solver;
  const auto s = make(0.3, 0.2, 0.1, 0.4, 1.7);
  SphereShape ball;
  ball.radius = 0.05;
  const auto A = SuperquadricBody::unturned(ball, Vector3r(0, 0, 0.149));
  const auto B = SuperquadricBody::superquadric(s, Vector3r::Zero(), Quaternionr::Identity());
  const auto r = solver.solve(B, A, A.pos, false);
  ASSERT_TRUE(r.touching);
  EXPECT_NEAR((r.normal - Vector3r::UnitZ()).norm(), 0, 1e-12);
  EXPECT_NEAR(r.depth, 1e-3, 1e-12);
  EXPECT_NEAR((0.5 * (r.point1 + r.point2) - Vector3r(0, 0, 0.0995)).norm(), 0, 1e-12);
}

TEST(SuperquadricsIp2, WallContactTakesTheWallMaterialByShape) {
  // docs/shapes/superquadrics.md: decided by shape (a PlaneShape), not body id, and
  // independent of the order in which the kernel passes the materials.
  Scene scene;
  auto mat = [](double kn, double ks, double phi, double bn) {
    return sudodem::make<SuperquadricsMat>(nlohmann::json{
        {"density", 1000}, {"Kn", kn}, {"Ks", ks}, {"frictionAngle", phi}, {"betan", bn}, {"betas", 0.0}});
  };
  scene.materials = {mat(1e5, 7e4, 0.3, 0.1), mat(1e6, 7e5, 0.7, 0.0), mat(3e5, 1e5, 0.2, 0.3)};
  auto sq = std::make_shared<Superquadrics>(make(0.1, 0.1, 0.1, 1, 1));
  scene.bodies.add(sq, 0, Vector3r::Zero());                              // id 0
  scene.bodies.add(std::make_shared<PlaneShape>(), 1, Vector3r::Zero());  // id 1
  scene.bodies.add(sq, 2, Vector3r::Zero());                              // id 2
  const auto ip2 = sudodem::make<Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys>();
  Contact wall;
  wall.id1 = 1;
  wall.id2 = 0;
  ip2->invoke(scene, *scene.materials[1], *scene.materials[0], wall);
  const auto& pw = static_cast<const SuperquadricsPhys&>(*wall.phys);
  EXPECT_EQ(pw.kn, 1e6);
  EXPECT_EQ(pw.ks, 7e5);
  EXPECT_DOUBLE_EQ(pw.tangensOfFrictionAngle, std::tan(0.7));
  EXPECT_EQ(pw.betan, 0.1);
  Contact pair;
  pair.id1 = 0;
  pair.id2 = 2;
  ip2->invoke(scene, *scene.materials[0], *scene.materials[2], pair);
  const auto& pp = static_cast<const SuperquadricsPhys&>(*pair.phys);
  EXPECT_DOUBLE_EQ(pp.kn, 2 * 1e5 * 3e5 / 4e5);
  EXPECT_DOUBLE_EQ(pp.ks, 2 * 7e4 * 1e5 / 1.7e5);
  EXPECT_DOUBLE_EQ(pp.tangensOfFrictionAngle, std::tan(0.2));
  EXPECT_EQ(pp.betan, 0.3);
  // The kernel passes the materials in the functor's order, which may be swapped: the same
  // physics to the last bit.
  Contact swapped;
  swapped.id1 = 0;
  swapped.id2 = 2;
  ip2->invoke(scene, *scene.materials[2], *scene.materials[0], swapped);
  const auto& ps = static_cast<const SuperquadricsPhys&>(*swapped.phys);
  EXPECT_EQ(ps.kn, pp.kn);
  EXPECT_EQ(ps.ks, pp.ks);
  EXPECT_EQ(ps.tangensOfFrictionAngle, pp.tangensOfFrictionAngle);
}

}  // namespace
}  // namespace sudodem

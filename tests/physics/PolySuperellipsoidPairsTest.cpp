// SPDX-License-Identifier: GPL-3.0-or-later
// Poly-superellipsoid particle contacts in whole scenes (plugin polysuperellipsoid with the
// superquadric plugin's material and law, dem-basic's spheres and integrator):
// - a symmetric poly-superellipsoid (rx+ = rx-, ry+ = ry-, rz+ = rz-) is the superellipsoid
//   of the same semi-axes and exponents: the same contact (normal, depth, point) and force
//   at the first step, the same motion over a short two-body collision;
// - superellipsoid-poly-superellipsoid and sphere-poly-superellipsoid pairs are dispatched
//   and touch where they overlap;
// - the CPU cost of a warm-started search for poly-superellipsoid pairs and for
//   superellipsoid pairs of the same sizes, through the SDK's generic ConvexBody, in one run
//   (printed, not asserted).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <vector>

#include "TestKernel.hpp"
#include "sudodem/CommonNormalSolver.hpp"
#include "sudodem/ConvexShape.hpp"
#include "sudodem/ScGeom.hpp"

namespace sudodem::test {
namespace {

nlohmann::json superquadric(double rx, double ry, double rz, double e1, double e2) {
  return {{"type", "Superquadrics"}, {"rx", rx}, {"ry", ry}, {"rz", rz}, {"eps1", e1}, {"eps2", e2}};
}
nlohmann::json polySuperellipsoid(const std::vector<double>& r, double e1, double e2) {
  return {{"type", "PolySuperellipsoid"}, {"rxyz", r}, {"eps", {e1, e2}}};
}

nlohmann::json unit(double w, double x, double y, double z) {
  const Quaternionr q = Quaternionr(w, x, y, z).normalized();
  return {q.w(), q.x(), q.y(), q.z()};
}

/// Two bodies overlapping slightly, moving towards each other and spinning, no gravity.
nlohmann::json twoBodies(const nlohmann::json& shape1, const nlohmann::json& shape2, long long steps) {
  return {
      {"sudodem", 1},
      {"dt", 1e-5},
      {"materials", {{{"type", "SuperquadricsMat"}, {"Kn", 1e5}, {"Ks", 7e4}, {"density", 2650}}}},
      {"bodies",
       {{{"shape", shape1},
         {"pos", {0, 0, 0}},
         {"ori", unit(0.9, 0.1, -0.3, 0.2)},
         {"vel", {0.2, 0.05, 0}},
         {"angVel", {1, -2, 0.5}}},
        {{"shape", shape2},
         {"pos", {0.17, 0.04, 0.03}},
         {"ori", unit(0.2, 0.7, 0.1, -0.4)},
         {"vel", {-0.2, 0, 0.01}},
         {"angVel", {-0.5, 0.3, 2}}}}},
      {"engines", nlohmann::json::array({{{"type", "ForceResetter"}},
                                         {{"type", "InsertionSortCollider"}, {"verletDist", 0.005}},
                                         {{"type", "InteractionLoop"}},
                                         {{"type", "NewtonIntegrator"}, {"damping", 0.0}, {"gravity", {0, 0, 0}}}})},
      {"run", {{"iterations", steps}}}};
}

/// Body 2 moved along x from body 1 to where the projections on x overlap by 1 - factor of
/// the touching distance (for these shapes and poses, an overlap of the bodies; the bodies
/// approach at 0.4 m/s, 4 um per step).
void placeAlongX(Simulation& sim, double factor) {
  auto& b = sim.scene.bodies;
  const Vector3r u = Vector3r::UnitX();
  const auto& s1 = dynamic_cast<const ConvexShape&>(*b.shape[0]);
  const auto& s2 = dynamic_cast<const ConvexShape&>(*b.shape[1]);
  const Real h = s1.supportValue(b.ori[0].conjugate() * u) + s2.supportValue(b.ori[1].conjugate() * (-u));
  b.pos[1] = b.pos[0] + factor * h * u;
}

TEST(PolySuperellipsoidPairs, SymmetricBodyIsTheSuperellipsoid) {
  const double rx = 0.1, ry = 0.07, rz = 0.05, e1 = 0.8, e2 = 1.3;
  const auto sq = superquadric(rx, ry, rz, e1, e2);
  const auto pse = polySuperellipsoid({rx, rx, ry, ry, rz, rz}, e1, e2);
  auto a = loadScene(twoBodies(sq, sq, 1), "pse-sym-sq");
  auto b = loadScene(twoBodies(pse, pse, 1), "pse-sym-pse");
  placeAlongX(*a, 0.9);
  placeAlongX(*b, 0.9);
  a->setup();
  b->setup();
  // The same bodies: mass and inertia from the same closed forms (rounding).
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(a->scene.bodies.mass[i], b->scene.bodies.mass[i], 1e-12 * a->scene.bodies.mass[i]);
    EXPECT_NEAR((a->scene.bodies.ori[i].coeffs() - b->scene.bodies.ori[i].coeffs()).norm(), 0, 1e-15);
  }
  a->step();
  b->step();
  const auto* ca = a->scene.contacts.find(0, 1);
  const auto* cb = b->scene.contacts.find(0, 1);
  ASSERT_TRUE(ca != nullptr && ca->isReal());
  ASSERT_TRUE(cb != nullptr && cb->isReal());
  const auto& ga = dynamic_cast<const ScGeom&>(*ca->geom);
  const auto& gb = dynamic_cast<const ScGeom&>(*cb->geom);
  // The support functions are the same closed form computed by two codes (fast powers in
  // one, libm's in the other, a few ulp apart), and each search stops within its tolerance
  // (a new contact: its last Newton step below 0.1 sqrt(1e-10) rad, leaving ~1e-12 rad): the
  // normals agree to 1e-11 rad, the depths (second order in the normal) to 1e-13 m, the
  // contact points (the support points move by J times the normal's difference) to 1e-12 m.
  EXPECT_NEAR((ga.normal - gb.normal).norm(), 0, 1e-11);
  EXPECT_NEAR(ga.penetrationDepth, gb.penetrationDepth, 1e-13);
  EXPECT_NEAR((ga.contactPoint - gb.contactPoint).norm(), 0, 1e-12);
  EXPECT_NEAR((ca->phys->force - cb->phys->force).norm(), 0, 1e-10 * ca->phys->force.norm());
  std::printf(
      "symmetric poly-superellipsoid vs superellipsoid, first contact: normal %.3g, depth %.3g m, point %.3g m\n",
      (ga.normal - gb.normal).norm(), std::abs(ga.penetrationDepth - gb.penetrationDepth),
      (ga.contactPoint - gb.contactPoint).norm());
  // A short collision (2000 steps, 20 ms: the bodies press together and separate): the
  // same motion to 1e-9 m and 1e-9 rad (rounding differences grow, slowly, over the run).
  a->limit.iterations = 2000;
  b->limit.iterations = 2000;
  a->run();
  b->run();
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR((a->scene.bodies.pos[i] - b->scene.bodies.pos[i]).norm(), 0, 1e-9);
    EXPECT_NEAR((a->scene.bodies.vel[i] - b->scene.bodies.vel[i]).norm(), 0, 1e-7);
    EXPECT_NEAR(a->scene.bodies.ori[i].angularDistance(b->scene.bodies.ori[i]), 0, 1e-9);
  }
}

TEST(PolySuperellipsoidPairs, SuperellipsoidAndSphereMeetPolySuperellipsoids) {
  // Body 2, a poly-superellipsoid, overlapping a superellipsoid and a sphere: dispatched
  // (Ig2_ConvexShape_ConvexShape and Ig2_Sphere_PolySuperellipsoid) and touching.
  const auto pse = polySuperellipsoid({0.1, 0.06, 0.07, 0.05, 0.05, 0.08}, 1.0, 1.0);
  for (const auto& other :
       {superquadric(0.1, 0.07, 0.05, 0.8, 1.3), nlohmann::json{{"type", "Sphere"}, {"radius", 0.06}}}) {
    auto sim = loadScene(twoBodies(other, pse, 1), "pse-mixed");
    placeAlongX(*sim, 0.9);
    sim->setup();
    sim->step();
    const std::string report = sim->dispatcher.describe(sim->scene);
    SCOPED_TRACE(report);
    const auto* c = sim->scene.contacts.find(0, 1);
    ASSERT_TRUE(c != nullptr && c->isReal());
    const auto& g = dynamic_cast<const ScGeom&>(*c->geom);
    EXPECT_GT(g.penetrationDepth, 0);
    EXPECT_LT(g.penetrationDepth, 0.05);
    EXPECT_NE(report.find(other.at("type") == "Sphere" ? "Ig2_Sphere_PolySuperellipsoid_PolySuperellipsoidGeom"
                                                       : "Ig2_ConvexShape_ConvexShape_PolySuperellipsoidGeom"),
              std::string::npos);
  }
}

#if defined(__SANITIZE_ADDRESS__)
constexpr int kSteps = 500;
#else
constexpr int kSteps = 20000;
#endif

/// The superquadric plugin's cost protocol (CommonNormal.WarmStartedContactCost) on two
/// shapes read through the SDK's generic ConvexBody: microseconds per warm contact.
double warmCost(const ConvexShape& s1, const ConvexShape& s2, bool smooth) {
  CommonNormalSolver solver;
  ConvexBody A = ConvexBody::placed(s1, Vector3r::Zero(), Quaternionr(0.8, 0.1, 0.4, -0.2).normalized());
  A.smooth = smooth;
  Quaternionr q2 = Quaternionr(0.3, 0.5, -0.2, 0.6).normalized();
  Vector3r u = Vector3r(0.3, 0.5, 0.8).normalized();
  std::vector<ConvexBody> states;
  const Quaternionr dq(AngleAxisr(1e-4, Vector3r(0.2, 0.9, -0.4).normalized()));
  const Quaternionr du(AngleAxisr(1e-4, Vector3r(0.7, -0.1, 0.3).normalized()));
  double factor = 1;
  for (int k = 0; k < kSteps; ++k) {
    q2 = (dq * q2).normalized();
    u = du * u;
    ConvexBody B = ConvexBody::placed(s2, Vector3r::Zero(), q2);
    B.smooth = smooth;
    Real ha, hb;
    A.support(u, ha, nullptr);
    B.support(-u, hb, nullptr);
    for (factor = std::min(factor + 0.002, 1.0);; factor -= 0.0005) {
      B.pos = factor * (ha + hb) * u;
      const auto r = solver.solve(A, B, B.pos, false);
      if (r.touching && r.depth > 1e-3) break;
    }
    states.push_back(B);
  }
  Vector3r n = solver.solve(A, states[0], states[0].pos, false).normal, nOld = n;
  const std::clock_t t0 = std::clock();
  for (int k = 1; k < kSteps; ++k) {
    const Vector3r p = n + nOld.cross(n).cross(n);
    const auto r = solver.solve(A, states[static_cast<std::size_t>(k)], p.normalized(), true);
    EXPECT_TRUE(r.touching);
    nOld = n;
    n = r.normal;
  }
  return 1e6 * static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC / (kSteps - 1);
}

TEST(PolySuperellipsoidPairs, WarmContactCostAgainstSuperellipsoids) {
  // Superellipsoids (0.1, 0.07, 0.05; 0.8, 1.3) and (0.1, 0.05, 0.06; 1.4, 0.9), and
  // poly-superellipsoids of about those sizes with unequal halves.
  auto sim = loadScene(twoBodies(superquadric(0.1, 0.07, 0.05, 0.8, 1.3), superquadric(0.1, 0.05, 0.06, 1.4, 0.9), 1),
                       "pse-cost-sq");
  auto pse = loadScene(twoBodies(polySuperellipsoid({0.1, 0.07, 0.07, 0.05, 0.05, 0.08}, 0.8, 1.3),
                                 polySuperellipsoid({0.1, 0.06, 0.05, 0.07, 0.06, 0.04}, 1.4, 0.9), 1),
                       "pse-cost-pse");
  const auto& sq = sim->scene.bodies.shape;
  const auto& ps = pse->scene.bodies.shape;
  const double usSq =
      warmCost(dynamic_cast<const ConvexShape&>(*sq[0]), dynamic_cast<const ConvexShape&>(*sq[1]), true);
  const double usPse =
      warmCost(dynamic_cast<const ConvexShape&>(*ps[0]), dynamic_cast<const ConvexShape&>(*ps[1]), true);
  std::printf(
      "warm-started contact through the SDK's ConvexBody: superellipsoids %.3f us, poly-superellipsoids %.3f us "
      "(ratio %.2f)\n",
      usSq, usPse, usPse / usSq);
  RecordProperty("superellipsoid_microseconds_per_contact", std::to_string(usSq));
  RecordProperty("polysuperellipsoid_microseconds_per_contact", std::to_string(usPse));
}

}  // namespace
}  // namespace sudodem::test

// SPDX-License-Identifier: GPL-3.0-or-later
// Superellipsoids in whole scenes (plugin superquadric with dem-basic's walls and integrator):
// - a turned body resting on a wall sits at its analytic height: semi-axis along the
//   vertical minus the static overlap m g / kn;
// - a torque-free asymmetric body conserves angular momentum and kinetic energy, and spun
//   near its intermediate axis flips with the period of the closed-form (Jacobi elliptic)
//   solution of Euler's equations (Landau & Lifshitz, Mechanics, §37);
// - spheres with SuperquadricsMat rest on a superellipsoid and on a sphere at the analytic
//   overlap m g / kn (Sphere-Sphere contacts take the same law through ScGeom);
// - the seed's example 1 (500 bodies falling into a box): a short run keeps every body in
//   the box and finite; the full run (label slow) ends at rest.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "TestKernel.hpp"

namespace sudodem::test {
namespace {

constexpr double kRho = 2650, kKn = 1e5;

nlohmann::json engines(double damping, double g) {
  return nlohmann::json::array({
      {{"type", "ForceResetter"}},
      {{"type", "InsertionSortCollider"}, {"verletDist", 0.005}},
      {{"type", "InteractionLoop"}},
      {{"type", "NewtonIntegrator"}, {"label", "newton"}, {"damping", damping}, {"gravity", {0, 0, -g}}},
  });
}

nlohmann::json superquadric(double rx, double ry, double rz, double e1, double e2) {
  return {{"type", "Superquadrics"}, {"rx", rx}, {"ry", ry}, {"rz", rz}, {"eps1", e1}, {"eps2", e2}};
}

TEST(SuperquadricsOnWall, TurnedBodyRestsAtAnalyticHeight) {
  // Local y (the shortest semi-axis, 0.05 m) turned to the vertical, then 37 degrees about z.
  const Quaternionr q = Quaternionr(AngleAxisr(37 * std::numbers::pi / 180, Vector3r::UnitZ())) *
                        Quaternionr(AngleAxisr(std::numbers::pi / 2, Vector3r::UnitX()));
  const double ry = 0.05, g = 9.81;
  nlohmann::json doc = {
      {"sudodem", 1},
      {"dt", 1e-4},
      {"materials", {{{"type", "SuperquadricsMat"}, {"Kn", kKn}, {"Ks", 0.7 * kKn}, {"density", kRho}}}},
      {"bodies",
       {{{"shape", superquadric(0.1, ry, 0.08, 0.8, 1.3)},
         {"pos", {0.3, -0.2, ry}},
         {"ori", {q.w(), q.x(), q.y(), q.z()}}},
        // sense 0: the wall acts on both sides.
        {{"shape", {{"type", "Wall"}, {"axis", 2}, {"sense", 0}}}, {"pos", {0, 0, 0}}}}},
      {"engines", engines(0.5, g)},
      {"run", {{"iterations", 60000}}}};
  auto sim = loadScene(doc, "sq-rest");
  const double m = sim->scene.bodies.mass[0];
  const double delta = m * g / kKn;
  sim->scene.bodies.pos[0].z() = ry - 1.1 * delta;
  sim->run();
  const auto& b = sim->scene.bodies;
  // Tolerance 1e-6 of the overlap: the damped oscillation (period 2 pi sqrt(m/kn) = 0.04 s)
  // has decayed far below that in 6 s.
  EXPECT_NEAR(ry - b.pos[0].z(), delta, 1e-6 * delta);
  EXPECT_LT(b.vel[0].norm(), 1e-9);
  // The contact is below the centre: no torque, no turning, no sliding (1e-12).
  EXPECT_LT((b.ori[0].coeffs() - q.coeffs()).norm(), 1e-12);
  EXPECT_NEAR(b.pos[0].x(), 0.3, 1e-12);
  EXPECT_NEAR(b.pos[0].y(), -0.2, 1e-12);
}

TEST(SuperquadricsMixed, SphereRestsOnSuperellipsoidAndOnSphereAtAnalyticOverlap) {
  // Spheres with SuperquadricsMat: on a fixed superellipsoid (Ig2_Sphere_Superquadrics,
  // SuperquadricsLaw) and on a fixed sphere (Ig2_Sphere_Sphere_ScGeom,
  // Law2_ScGeom_SuperquadricsPhys_SuperquadricsLaw). Both rest at the overlap m g / kn, with
  // kn the harmonic mean of equal Kn, i.e. Kn.
  const double r = 0.05, rz = 0.06, g = 9.81;
  const nlohmann::json sphere = {{"type", "Sphere"}, {"radius", r}};
  nlohmann::json doc = {
      {"sudodem", 1},
      {"dt", 1e-4},
      {"materials", {{{"type", "SuperquadricsMat"}, {"Kn", kKn}, {"Ks", 0.7 * kKn}, {"density", kRho}}}},
      {"bodies",
       {{{"shape", superquadric(0.1, 0.08, rz, 0.8, 1.3)}, {"pos", {0, 0, 0}}, {"fixed", true}},
        {{"shape", sphere}, {"pos", {0, 0, rz + r}}},
        {{"shape", sphere}, {"pos", {1, 0, 0}}, {"fixed", true}},
        {{"shape", sphere}, {"pos", {1, 0, 2 * r}}}}},
      {"engines", engines(0.5, g)},
      {"run", {{"iterations", 60000}}}};
  auto sim = loadScene(doc, "sq-mixed");
  auto& b = sim->scene.bodies;
  const double delta = b.mass[1] * g / kKn;
  b.pos[1].z() -= 1.1 * delta;
  b.pos[3].z() -= 1.1 * delta;
  sim->run();
  // Tolerance 1e-6 of the overlap, as for the body on a wall (the damped oscillation has
  // decayed far below that); on the axis: no sideways motion (1e-12).
  EXPECT_NEAR(rz + r - b.pos[1].z(), delta, 1e-6 * delta);
  EXPECT_NEAR(2 * r - (b.pos[3].z() - b.pos[2].z()), delta, 1e-6 * delta);
  EXPECT_LT(b.vel[1].norm(), 1e-9);
  EXPECT_LT(b.vel[3].norm(), 1e-9);
  EXPECT_NEAR(b.pos[1].x(), 0, 1e-12);
  EXPECT_NEAR(b.pos[3].x(), 1, 1e-12);
  EXPECT_EQ(sim->scene.contacts.size() > 0, true);
  int real = 0;
  for (const auto& c : sim->scene.contacts) real += c.isReal() ? 1 : 0;
  EXPECT_EQ(real, 2);
}

/// One free body: semi-axes 0.1, 0.06, 0.03 (I_x < I_y < I_z), no gravity, no contacts.
nlohmann::json spinningBody(const Vector3r& w, double dt, long long steps) {
  return {
      {"sudodem", 1},
      {"dt", dt},
      {"materials", {{{"type", "SuperquadricsMat"}, {"density", kRho}}}},
      {"bodies",
       {{{"shape", superquadric(0.1, 0.06, 0.03, 0.7, 1.2)}, {"pos", {0, 0, 0}}, {"angVel", {w.x(), w.y(), w.z()}}}}},
      {"engines", engines(0.0, 0.0)},
      {"run", {{"iterations", steps}}}};
}

double rotationalEnergyOf(const BodyStore& b, std::size_t i) {
  const Vector3r Lb = b.ori[i].conjugate() * b.angMom[i];
  return 0.5 * (Lb.array().square() / b.inertia[i].array()).sum();
}
double rotationalEnergy(const BodyStore& b) { return rotationalEnergyOf(b, 0); }

TEST(SuperquadricsRotation, TorqueFreeBodyConservesMomentumAndEnergy) {
  auto sim = loadScene(spinningBody(Vector3r(3, 1, 10), 1e-4, 10000), "sq-spin");
  const Vector3r L0 = sim->scene.bodies.angMom[0];
  const double E0 = rotationalEnergy(sim->scene.bodies);
  sim->run();
  const double E1 = rotationalEnergy(sim->scene.bodies);
  // Relative drift over 10^4 steps (|w| dt = 1e-3 rad per step): below 1e-6 (issue's criterion).
  EXPECT_LT((sim->scene.bodies.angMom[0] - L0).norm(), 1e-6 * L0.norm());
  EXPECT_LT(std::abs(E1 - E0), 1e-6 * E0);
  std::printf("torque-free body: relative energy drift %.3g over 1e4 steps\n", std::abs(E1 - E0) / E0);
}

/// Complete elliptic integral of the first kind by the arithmetic-geometric mean.
double ellipticK(double k) {
  double a = 1, b = std::sqrt(1 - k * k);
  for (int i = 0; i < 40; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return std::numbers::pi / (2 * a);
}

TEST(SuperquadricsRotation, IntermediateAxisFlipsWithClosedFormPeriod) {
  const Vector3r w0(0.5, 10, 0.5);
  const double dt = 2e-5;
  auto sim = loadScene(spinningBody(w0, dt, 1), "sq-flip");
  const Vector3r I = sim->scene.bodies.inertia[0];
  ASSERT_LT(I.x(), I.y());
  ASSERT_LT(I.y(), I.z());
  // Closed form (Landau & Lifshitz §37) from E and L^2 of the initial spin.
  const Vector3r L = I.cwiseProduct(w0);
  const double M2 = L.squaredNorm(), E2 = L.dot(w0);  // E2 = 2 E
  double I1 = I.x(), I3 = I.z();
  if (M2 < E2 * I.y()) std::swap(I1, I3);  // the other side of the separatrix
  const double I2 = I.y();
  const double k2 = (I2 - I1) * (E2 * I3 - M2) / ((I3 - I2) * (M2 - E2 * I1));
  const double rate = std::sqrt((I3 - I2) * (M2 - E2 * I1) / (I1 * I2 * I3));
  const double halfPeriod = 2 * ellipticK(std::sqrt(k2)) / rate;  // omega_2 ~ sn changes sign every 2K
  // Time the sign changes of the body-frame omega_2 (linear interpolation between steps).
  sim->setup();
  std::vector<double> crossings;
  auto wy = [&] {
    const auto& b = sim->scene.bodies;
    return (b.ori[0].conjugate() * b.angMom[0]).y() / b.inertia[0].y();
  };
  double prev = wy();
  const long long maxSteps = static_cast<long long>(5.5 * halfPeriod / dt);
  for (long long k = 0; k < maxSteps && crossings.size() < 5; ++k) {
    sim->step();
    const double cur = wy();
    if ((prev > 0) != (cur > 0)) crossings.push_back(sim->scene.time - dt * cur / (cur - prev));
    prev = cur;
  }
  ASSERT_GE(crossings.size(), 4u) << "half period " << halfPeriod;
  const double measured = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  // Second-order integration at |w| dt = 2e-4 rad: the period to 1e-3 relative (the flip
  // time depends on log(1/perturbation), which the integration error barely shifts).
  EXPECT_NEAR(measured, halfPeriod, 1e-3 * halfPeriod);
  std::printf("intermediate-axis flip: half period %.6f s measured, %.6f s closed form\n", measured, halfPeriod);
}

// ---- seed example 1 ------------------------------------------------------------------

struct BoxCheck {
  int outside = 0;
  bool finite = true;
};

BoxCheck checkInsideBox(const Scene& s) {
  // Box of scenes/example1-superellipsoids.json: x, y in [-0.1, 0.9], z >= -0.1. A centre
  // outside, or a bounding box more than 10 % of r through a wall, counts as escaped.
  BoxCheck c;
  const auto& b = s.bodies;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.isFixed(static_cast<BodyId>(i))) continue;
    if (!b.pos[i].allFinite() || !b.vel[i].allFinite()) c.finite = false;
    const double tol = 0.01;
    if (b.aabbMin[i].x() < -0.1 - tol || b.aabbMax[i].x() > 0.9 + tol || b.aabbMin[i].y() < -0.1 - tol ||
        b.aabbMax[i].y() > 0.9 + tol || b.aabbMin[i].z() < -0.1 - tol)
      ++c.outside;
  }
  return c;
}

TEST(SuperquadricsExample1, ShortRunStaysInTheBox) {
  auto doc = readSourceScene("scenes/example1-superellipsoids.json");
  doc["engines"].erase(4);  // no recorder
  auto sim = loadScene(doc, "example1-short");
  sim->limit.iterations = 3000;
  sim->run();
  const auto c = checkInsideBox(sim->scene);
  EXPECT_TRUE(c.finite);
  EXPECT_EQ(c.outside, 0);
  EXPECT_EQ(sim->movableBodies(), 500u);
}

// Disabled in the normal suite (minutes); run by the ctest entry example1_superellipsoids_to_rest (label slow).
TEST(SuperquadricsExample1Slow, DISABLED_EndsAtRestInsideTheBox) {
  auto doc = readSourceScene("scenes/example1-superellipsoids.json");
  doc["engines"].erase(4);
  auto sim = loadScene(doc, "example1-full");
  const auto& b = sim->scene.bodies;
  std::vector<double> z0(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) z0[i] = b.pos[i].z();
  sim->run();
  double released = 0, kinetic = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.isFixed(static_cast<BodyId>(i))) continue;
    released += b.mass[i] * 9.8 * (z0[i] - b.pos[i].z());
    kinetic += 0.5 * b.mass[i] * b.vel[i].squaredNorm() + rotationalEnergyOf(b, i);
  }
  const auto c = checkInsideBox(sim->scene);
  EXPECT_TRUE(c.finite);
  EXPECT_EQ(c.outside, 0);
  // The criterion: at rest = kinetic energy below 1e-6 of the released potential energy.
  EXPECT_LT(kinetic, 1e-6 * released) << "kinetic " << kinetic << " J, released " << released << " J";
  std::printf("example 1 after %lld steps: kinetic %.3g J, released potential %.4g J (ratio %.3g)\n", sim->scene.iter,
              kinetic, released, kinetic / released);
}

}  // namespace
}  // namespace sudodem::test

// SPDX-License-Identifier: GPL-3.0-or-later
// A sphere and a wall with a linear spring contact, against closed forms:
// - at rest on the wall the overlap is m g / kn (static equilibrium);
// - an elastic impact (no damping, no gravity) lasts half a period of the mass-spring
//   oscillator, pi sqrt(m / kn), and the sphere leaves with the speed it arrived with.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "SceneBuilder.hpp"
#include "TestKernel.hpp"

namespace sudodem::test {
namespace {

constexpr double kR = 0.01, kRho = 2650, kKn = 1e5;

double sphereMass() { return kRho * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR; }

nlohmann::json sphereOnWall(double z0, double vz, double damping, double g, double dt) {
  return {
      {"sudodem", 1},
      {"dt", dt},
      {"materials", {{{"type", "RolFrictMat"}, {"label", "grain"}, {"Kn", kKn}, {"Ks", 0.7 * kKn}, {"density", kRho}}}},
      {"bodies",
       {{{"shape", {{"type", "Sphere"}, {"radius", kR}}}, {"pos", {0, 0, z0}}, {"vel", {0, 0, vz}}},
        {{"shape", {{"type", "Wall"}, {"axis", 2}, {"sense", 1}}}, {"pos", {0, 0, 0}}}}},
      {"engines",
       sphereEngines(damping, {0, 0, -g}, {{"type", "RollingResistanceLaw"}, {"use_rolling_resistance", false}}, 1e-4)},
      {"run", {{"iterations", 1}}}};
}

TEST(SphereOnWall, RestsWithOverlapMgOverKn) {
  const double g = 9.81, dt = 1e-5;
  // Start 10% above the static overlap; damping brings it to rest.
  const double delta = sphereMass() * g / kKn;
  auto sim = loadScene(sphereOnWall(kR - 1.1 * delta, 0, 0.5, g, dt), "rest");
  sim->limit.iterations = 200000;
  sim->run();
  const double overlap = kR - sim->scene.bodies.pos[0].z();
  // Tolerance 1e-6 relative: the damped oscillation has decayed far below that.
  EXPECT_NEAR(overlap, delta, 1e-6 * delta);
  EXPECT_LT(std::abs(sim->scene.bodies.vel[0].z()), 1e-9);
}

TEST(SphereOnWall, ElasticImpactDurationAndRebound) {
  const double m = sphereMass();
  const double tContact = std::numbers::pi * std::sqrt(m / kKn);
  const double dt = tContact / 2000;
  const double v0 = 0.1;
  // Touching the wall after a few steps, moving down at v0.
  auto sim = loadScene(sphereOnWall(kR + 5 * v0 * dt, -v0, 0.0, 0.0, dt), "impact");
  sim->setup();
  long long firstContact = -1, lastContact = -1;
  for (int k = 0; k < 10000; ++k) {
    sim->step();
    const bool touching = sim->scene.bodies.pos[0].z() < kR;
    if (touching && firstContact < 0) firstContact = sim->scene.iter;
    if (touching) lastContact = sim->scene.iter;
    if (firstContact >= 0 && !touching && sim->scene.iter > lastContact + 10) break;
  }
  ASSERT_GE(firstContact, 0);
  const double duration = static_cast<double>(lastContact - firstContact + 1) * dt;
  // Leapfrog resolves the contact to within a step at each end.
  EXPECT_NEAR(duration, tContact, 2 * dt);
  // Symplectic integration of a linear spring: the rebound speed equals the impact speed
  // to O(dt^2); 1e-5 relative is far above that and far below any real energy error.
  EXPECT_NEAR(sim->scene.bodies.vel[0].z(), v0, 1e-5 * v0);
}

}  // namespace
}  // namespace sudodem::test

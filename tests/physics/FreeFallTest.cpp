// SPDX-License-Identifier: GPL-3.0-or-later
// Free fall under gravity, compared with the exact leapfrog solution.
//
// Leapfrog (velocities at half steps): v_n = v_{n-1} + a dt, z_n = z_{n-1} + v_n dt, so after
// n steps from rest z_n = z_0 - a dt^2 n (n + 1) / 2 exactly (in exact arithmetic). SudoDEM's
// local damping includes gravity: for a body falling freely, a and v + a dt/2 have the same
// sign at every step, so the damped acceleration is exactly g (1 - damping).
// Tolerance: 1e-12 relative to the drop, the round-off of 10^4 additions.

#include <gtest/gtest.h>

#include "SceneBuilder.hpp"
#include "TestKernel.hpp"

namespace sudodem::test {
namespace {

nlohmann::json freeFallScene(double damping) {
  return {{"sudodem", 1},
          {"dt", 1e-4},
          {"materials", {{{"type", "RolFrictMat"}, {"density", 2650}}}},
          {"bodies", {{{"shape", {{"type", "Sphere"}, {"radius", 0.1}}}, {"pos", {0, 0, 100}}}}},
          {"engines", sphereEngines(damping, {0, 0, -9.81},
                                    {{"type", "RollingResistanceLaw"}, {"use_rolling_resistance", false}})},
          {"run", {{"iterations", 10000}}}};
}

void checkFall(double damping) {
  auto sim = loadScene(freeFallScene(damping), "freefall");
  const long long n = 10000;
  sim->run();
  const double a = 9.81 * (1 - damping), dt = 1e-4;
  const double dropExact = a * dt * dt * static_cast<double>(n) * static_cast<double>(n + 1) / 2;
  const double drop = 100 - sim->scene.bodies.pos[0].z();
  EXPECT_NEAR(drop, dropExact, 1e-12 * dropExact);
  EXPECT_NEAR(sim->scene.bodies.vel[0].z(), -a * dt * static_cast<double>(n), 1e-12 * a * dt * static_cast<double>(n));
  EXPECT_EQ(sim->scene.bodies.pos[0].x(), 0.0);
  EXPECT_EQ(sim->scene.iter, n);
  EXPECT_NEAR(sim->scene.time, static_cast<double>(n) * dt, 1e-12);
}

TEST(FreeFall, UndampedMatchesExactLeapfrog) { checkFall(0.0); }
TEST(FreeFall, DampedFallsWithReducedGravity) { checkFall(0.1); }
TEST(FreeFall, StronglyDamped) { checkFall(0.7); }

TEST(FreeFall, BlockedDofKeepsPrescribedVelocity) {
  auto doc = freeFallScene(0.0);
  doc["bodies"][0]["blockedDOFs"] = "z";
  doc["bodies"][0]["vel"] = {1.0, 0, 0.5};
  auto sim = loadScene(doc, "freefall-blocked");
  sim->run();
  // z is blocked: gravity does not act, the prescribed velocity is kept.
  EXPECT_DOUBLE_EQ(sim->scene.bodies.vel[0].z(), 0.5);
  EXPECT_NEAR(sim->scene.bodies.pos[0].z(), 100 + 0.5 * 1e-4 * 10000, 1e-9);
  EXPECT_NEAR(sim->scene.bodies.pos[0].x(), 1.0, 1e-9);
}

}  // namespace
}  // namespace sudodem::test

// SPDX-License-Identifier: GPL-3.0-or-later
// A sphere with its rotations blocked slides on a floor: the shear force is capped at
// mu N (Coulomb), so it decelerates at mu g and stops after v0^2 / (2 mu g).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "SceneBuilder.hpp"
#include "TestKernel.hpp"

namespace sudodem::test {
namespace {

TEST(Sliding, ShearForceCappedAtMuN) {
  const double r = 0.01, rho = 2650, kn = 1e6, g = 9.81, mu = 0.3, v0 = 0.2, dt = 1e-5;
  const double m = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double delta = m * g / kn;
  nlohmann::json doc = {
      {"sudodem", 1},
      {"dt", dt},
      {"variables", {{"mu", mu}}},
      {"materials",
       {{{"type", "RolFrictMat"}, {"Kn", kn}, {"Ks", kn}, {"frictionAngle", "atan(mu)"}, {"density", rho}}}},
      {"bodies",
       {{{"shape", {{"type", "Sphere"}, {"radius", r}}},
         {"pos", {0, 0, r - delta}},
         {"vel", {v0, 0, 0}},
         {"blockedDOFs", "XYZ"}},
        {{"shape", {{"type", "Wall"}, {"axis", 2}, {"sense", 1}}}, {"pos", {0, 0, 0}}}}},
      {"engines",
       sphereEngines(0.0, {0, 0, -g}, {{"type", "RollingResistanceLaw"}, {"use_rolling_resistance", false}}, 1e-4)},
      {"run", {{"iterations", 1}}}};
  auto sim = loadScene(doc, "sliding");
  sim->setup();
  const double tStop = v0 / (mu * g);
  const auto steps = static_cast<long long>(0.5 * tStop / dt);
  double maxRatioError = 0;
  for (long long k = 0; k < steps; ++k) {
    sim->step();
    const auto* c = sim->scene.contacts.find(0, 1);
    ASSERT_NE(c, nullptr);
    ASSERT_TRUE(c->isReal());
    const double fn = c->phys->normalForce.norm(), fs = c->phys->shearForce.norm();
    if (k > 10) maxRatioError = std::max(maxRatioError, std::abs(fs - mu * fn) / (mu * fn));
  }
  // While sliding the cap holds to round-off.
  EXPECT_LT(maxRatioError, 1e-12);
  // Deceleration mu g: v(t) = v0 - mu g t; the normal force oscillates by a tiny amount
  // around m g, so 1e-4 relative.
  const double t = static_cast<double>(steps) * dt;
  EXPECT_NEAR(sim->scene.bodies.vel[0].x(), v0 - mu * g * t, 1e-4 * v0);
  // Run to a stop: the distance is v0^2 / (2 mu g) to within the distance of a few steps.
  sim->limit.iterations = static_cast<long long>(1.5 * tStop / dt);
  sim->run();
  EXPECT_NEAR(sim->scene.bodies.pos[0].x(), v0 * v0 / (2 * mu * g), 1e-4 * v0 * v0 / (2 * mu * g) + 10 * v0 * dt);
  // Once stuck, the elastic shear spring (ks = kn) released from mu N oscillates with speed
  // amplitude mu g sqrt(m / ks) (3.1e-4 m/s here): bounded by that, not sliding on.
  EXPECT_LE(std::abs(sim->scene.bodies.vel[0].x()), 1.01 * mu * g * std::sqrt(m / kn));
}

}  // namespace
}  // namespace sudodem::test

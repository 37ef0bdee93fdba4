// SPDX-License-Identifier: GPL-3.0-or-later
// The long regression scenes (tests/regression/long), checked loosely against physics
// rather than against a recorded run: what a reference cannot tell, namely whether the
// numbers are right.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ObservablesRecorder.hpp"
#include "TestKernel.hpp"

namespace sudodem {
namespace {

std::unique_ptr<Simulation> longScene(const std::string& stem) {
  auto doc = test::readSourceScene("tests/regression/long/" + stem + ".json");
  auto sim = test::loadScene(doc, stem);
  sim->setup();
  return sim;
}

// The body that is not a wall.
constexpr std::size_t kParticle = 1;

TEST(PhysicalTargets, SphereRestsOnWallWithOverlapMgOverKn) {
  auto sim = longScene("sphere-rest-on-wall");
  sim->run();
  const auto& b = sim->scene.bodies;
  const double r = 0.01, kn = 1e5, g = 9.81;
  const double expected = b.mass[kParticle] * g / kn;
  const double overlap = r - b.pos[kParticle].z();
  EXPECT_NEAR(overlap, expected, 0.01 * expected) << "rest overlap vs m g / kn";
  EXPECT_LT(b.vel[kParticle].norm(), 1e-6) << "not at rest";
  // At rest the contact carries the weight, and the stress observable sees it.
  const auto s = ObservablesRecorder::sample(sim->scene);
  EXPECT_EQ(s["contacts"].get<int>(), 1);
  const double szz = s["stress"][8].get<double>();
  const double volume = 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_NEAR(szz, -b.mass[kParticle] * g * (r - overlap) / volume, 0.01 * std::abs(szz));
}

TEST(PhysicalTargets, ElasticBounceConservesEnergy) {
  auto sim = longScene("elastic-bounce");
  auto& b = sim->scene.bodies;
  const double r = 0.01, g = 9.81;
  const double m = b.mass[kParticle];
  // In free flight: kinetic + potential. (Inside a contact the leapfrog's half-step
  // velocities make the sum oscillate by ~omega dt; what matters is what comes out.)
  auto energy = [&] { return 0.5 * m * b.vel[kParticle].squaredNorm() + m * g * b.pos[kParticle].z(); };
  const double e0 = energy(), z0 = b.pos[kParticle].z();
  double emax = e0, emin = e0;
  int bounces = 0;
  bool inContact = false;
  std::vector<double> apex;  // highest point of each flight after a bounce
  for (long long i = 0; i < sim->limit.iterations; ++i) {
    sim->step();
    const double z = b.pos[kParticle].z();
    const bool touching = z < r;
    if (touching && !inContact) ++bounces;
    if (!touching && bounces > 0) {
      const double e = energy();
      emax = std::max(emax, e);
      emin = std::min(emin, e);
      if (apex.size() < static_cast<std::size_t>(bounces)) apex.push_back(z);
      apex.back() = std::max(apex.back(), z);
    }
    inContact = touching;
  }
  ASSERT_GE(bounces, 2);
  // A linear spring without damping returns what it took: no gain, no loss.
  EXPECT_LT((emax - e0) / e0, 1e-3) << "energy gained in a bounce";
  EXPECT_LT((e0 - emin) / e0, 1e-3) << "energy lost in a bounce";
  // Flights that ended in another bounce reached their top.
  for (std::size_t i = 0; i + 1 < static_cast<std::size_t>(bounces) && i < apex.size(); ++i) {
    EXPECT_NEAR(apex[i], z0, 1e-3 * z0) << "rebound height after bounce " << i + 1;
  }
}

TEST(PhysicalTargets, SuperquadricRestsFlatWithOverlapMgOverKn) {
  auto sim = longScene("superquadric-rest-on-wall");
  sim->run();
  const auto& b = sim->scene.bodies;
  const double rz = 0.01, kn = 1e5, g = 9.81;
  const double expected = b.mass[kParticle] * g / kn;
  const double overlap = rz - b.pos[kParticle].z();
  EXPECT_NEAR(overlap, expected, 0.02 * expected) << "rest overlap vs m g / kn";
  EXPECT_LT(b.vel[kParticle].norm(), 1e-5);
  EXPECT_LT(b.angVel[kParticle].norm(), 1e-3);
}

}  // namespace
}  // namespace sudodem

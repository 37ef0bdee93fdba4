// SPDX-License-Identifier: GPL-3.0-or-later
// Seed example 4 (scenes/example4-polysuperellipsoids.json): poly-superellipsoids deposited
// layer by layer into a box of five walls by a LayerInserter.
// - make test: the first two layers (12 000 steps) stay inside the box, finite, and every
//   inserted grain is a dynamic body.
// - label slow (example4_polysuperellipsoids_to_rest): the whole scene (all 200 grains in,
//   then the settling stage) ends at rest inside the box: kinetic energy below 1e-6 of the
//   potential energy the grains released since they were inserted (the criterion of the
//   other seed examples).

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "TestKernel.hpp"

namespace sudodem::test {
namespace {

struct BoxCheck {
  int outside = 0;
  bool finite = true;
};

/// The box of the scene: x in [-0.5, 0.5], y in [-0.35, 0.35], z >= 0. A grain whose bounding
/// box crosses a wall by more than 1 cm (a tenth of its size) has escaped.
BoxCheck checkInsideBox(const Scene& s) {
  BoxCheck c;
  const auto& b = s.bodies;
  const double tol = 0.01;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.isFixed(static_cast<BodyId>(i))) continue;
    if (!b.pos[i].allFinite() || !b.vel[i].allFinite() || !b.angVel[i].allFinite()) c.finite = false;
    if (b.aabbMin[i].x() < -0.5 - tol || b.aabbMax[i].x() > 0.5 + tol || b.aabbMin[i].y() < -0.35 - tol ||
        b.aabbMax[i].y() > 0.35 + tol || b.aabbMin[i].z() < -tol)
      ++c.outside;
  }
  return c;
}

nlohmann::json example4() {
  auto doc = readSourceScene("scenes/example4-polysuperellipsoids.json");
  auto& engines = doc["engines"];
  for (std::size_t k = 0; k < engines.size(); ++k) {
    if (engines[k]["type"] == "Recorder") {
      engines.erase(k);  // no output file
      break;
    }
  }
  return doc;
}

TEST(PolySuperellipsoidExample4, FirstLayersStayInTheBox) {
  auto sim = loadScene(example4(), "example4-short");
  sim->maxSteps = 12000;  // insertions at steps 0 and 10 000
  sim->run();
  const auto c = checkInsideBox(sim->scene);
  EXPECT_TRUE(c.finite);
  EXPECT_EQ(c.outside, 0);
  // Two insertions of up to 200 grains in a 2 m slab: a few tens each (bounding spheres apart).
  const auto grains = sim->movableBodies();
  EXPECT_GE(grains, 40u);
  EXPECT_LE(grains, 200u);
  EXPECT_EQ(grains + 5, sim->scene.bodies.size());  // the five walls are the only fixed bodies
}

// Disabled in the normal suite (about a minute); run by the ctest entry
// example4_polysuperellipsoids_to_rest (label slow).
TEST(PolySuperellipsoidExample4Slow, DISABLED_EndsAtRestInsideTheBox) {
  auto sim = loadScene(example4(), "example4-full");
  const auto& b = sim->scene.bodies;
  // Height of each grain when it was first seen (at most 256 steps after its insertion, when
  // it has fallen at most 2.6 cm: the released energy is underestimated, the test is stricter).
  std::vector<double> z0;
  auto record = [&](const Simulation& s, long long, long long) {
    for (std::size_t i = z0.size(); i < s.scene.bodies.size(); ++i) z0.push_back(s.scene.bodies.pos[i].z());
  };
  record(*sim, 0, 0);
  sim->run(record);
  record(*sim, 0, 0);
  double released = 0, kinetic = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.isFixed(static_cast<BodyId>(i))) continue;
    released += b.mass[i] * 9.8 * (z0[i] - b.pos[i].z());
    const Vector3r wl = b.ori[i].toRotationMatrix().transpose() * b.angVel[i];
    kinetic += 0.5 * b.mass[i] * b.vel[i].squaredNorm() + 0.5 * wl.dot(b.inertia[i].asDiagonal() * wl);
  }
  const auto c = checkInsideBox(sim->scene);
  EXPECT_TRUE(c.finite);
  EXPECT_EQ(c.outside, 0);
  EXPECT_EQ(sim->movableBodies(), 200u);
  EXPECT_LT(kinetic, 1e-6 * released) << "kinetic " << kinetic << " J, released " << released << " J";
  std::printf("example 4 after %lld steps: %zu grains, kinetic %.3g J, released potential %.4g J (ratio %.3g)\n",
              sim->scene.iter, sim->movableBodies(), kinetic, released, kinetic / released);
}

}  // namespace
}  // namespace sudodem::test

// SPDX-License-Identifier: GPL-3.0-or-later
// Seed example 5 (scenes/example5-superellipses-2d.json): ellipses deposited layer by layer
// into a 2D box (ground and two side walls) by a LayerInserter, in a 2D scene.
// - make test: the first layers (800 steps, insertions every 100) stay inside the box,
//   finite and in the plane, and every inserted body is a dynamic superellipse.
// - label slow (example5_superellipses_2d_to_rest): the whole scene (more than 2000 bodies,
//   then the settling stage) ends at rest inside the box: kinetic energy below 1e-6 of the
//   potential energy the bodies released since they were inserted (the criterion of the
//   other seed examples).

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "TestKernel.hpp"
#include "sudodem/ConvexShape.hpp"

namespace sudodem::test {
namespace {

struct BoxCheck {
  int outside = 0;
  int offPlane = 0;
  bool finite = true;
};

/// The box of the scene: x in [-25, 25], y >= -5. A body whose extent (its support values
/// along the axes) crosses a wall by more than 5 cm (a tenth of its minor semi-axis) has
/// escaped.
BoxCheck checkInsideBox(const Scene& s) {
  BoxCheck c;
  const auto& b = s.bodies;
  const double tol = 0.05;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.pos[i].z() != 0 || b.vel[i].z() != 0 || b.angVel[i].x() != 0 || b.angVel[i].y() != 0) ++c.offPlane;
    if (b.isFixed(static_cast<BodyId>(i))) continue;
    if (!b.pos[i].allFinite() || !b.vel[i].allFinite() || !b.angVel[i].allFinite()) c.finite = false;
    const auto* shape = dynamic_cast<const ConvexShape*>(b.shape[i].get());
    if (shape == nullptr) {
      ++c.outside;
      continue;
    }
    const Matrix3r R = b.ori[i].toRotationMatrix();
    const double hx = shape->supportValue(R.row(0).transpose()), hy = shape->supportValue(R.row(1).transpose());
    if (b.pos[i].x() - hx < -25 - tol || b.pos[i].x() + hx > 25 + tol || b.pos[i].y() - hy < -5 - tol) ++c.outside;
  }
  return c;
}

nlohmann::json example5() {
  auto doc = readSourceScene("scenes/example5-superellipses-2d.json");
  auto& engines = doc["engines"];
  for (std::size_t k = 0; k < engines.size(); ++k) {
    if (engines[k]["type"] == "Recorder") {
      engines.erase(k);  // no output file
      break;
    }
  }
  return doc;
}

TEST(SuperellipseExample5, FirstLayersStayInTheBox) {
  auto sim = loadScene(example5(), "example5-short");
  sim->maxSteps = 800;  // insertions at steps 0, 100, ..., 700
  sim->run();
  const auto c = checkInsideBox(sim->scene);
  EXPECT_TRUE(c.finite);
  EXPECT_EQ(c.outside, 0);
  EXPECT_EQ(c.offPlane, 0);
  // Eight insertions of up to 100 bodies each in a 50 x 10 m slab: nearly all fit.
  const auto grains = sim->movableBodies();
  EXPECT_GE(grains, 700u);
  EXPECT_LE(grains, 800u);
  EXPECT_EQ(grains + 3, sim->scene.bodies.size());  // the three walls are the only fixed bodies
}

// Disabled in the normal suite (minutes); run by the ctest entry
// example5_superellipses_2d_to_rest (label slow).
TEST(SuperellipseExample5Slow, DISABLED_EndsAtRestInsideTheBox) {
  auto sim = loadScene(example5(), "example5-full");
  const auto& b = sim->scene.bodies;
  // Height of each body when it was first seen (at most 256 steps after its insertion: the
  // released energy is underestimated, the test is stricter).
  std::vector<double> y0;
  auto record = [&](const Simulation& s, long long, long long) {
    for (std::size_t i = y0.size(); i < s.scene.bodies.size(); ++i) y0.push_back(s.scene.bodies.pos[i].y());
  };
  record(*sim, 0, 0);
  sim->run(record);
  record(*sim, 0, 0);
  double released = 0, kinetic = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.isFixed(static_cast<BodyId>(i))) continue;
    released += b.mass[i] * 10.0 * (y0[i] - b.pos[i].y());
    kinetic += 0.5 * b.mass[i] * b.vel[i].squaredNorm() + 0.5 * b.inertia[i].z() * b.angVel[i].z() * b.angVel[i].z();
  }
  const auto c = checkInsideBox(sim->scene);
  EXPECT_TRUE(c.finite);
  EXPECT_EQ(c.outside, 0);
  EXPECT_EQ(c.offPlane, 0);
  EXPECT_GT(sim->movableBodies(), 2000u);
  EXPECT_LT(kinetic, 1e-6 * released) << "kinetic " << kinetic << " J, released " << released << " J";
  std::printf("example 5 after %lld steps: %zu bodies, kinetic %.3g J, released potential %.4g J (ratio %.3g)\n",
              sim->scene.iter, sim->movableBodies(), kinetic, released, kinetic / released);
}

}  // namespace
}  // namespace sudodem::test

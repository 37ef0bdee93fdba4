// SPDX-License-Identifier: GPL-3.0-or-later
// Contacts of poly-superellipsoids without a scene file:
// - the wall functor's depth and points against a brute-force minimum over a dense surface
//   sampling, for random orientations and both sides of a two-sided wall; a one-sided wall
//   ignores a body behind it;
// - the Ip2 rule (the SDK's linearContactRule): a wall contact takes the wall's material,
//   particle pairs the harmonic means;
// - the geometry's state survives a save and load.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "Ig2_Wall_PolySuperellipsoid_PolySuperellipsoidGeom.hpp"
#include "Ip2_PolySuperellipsoidMat_PolySuperellipsoidMat_PolySuperellipsoidPhys.hpp"
#include "PolySuperellipsoid.hpp"
#include "PolySuperellipsoidGeom.hpp"
#include "PolySuperellipsoidMat.hpp"
#include "sudodem/Contact.hpp"
#include "sudodem/PlaneShape.hpp"
#include "sudodem/Registrar.hpp"
#include "sudodem/Scene.hpp"

namespace sudodem {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr int kGrid = 100;
#else
constexpr int kGrid = 400;
#endif

std::shared_ptr<PolySuperellipsoid> grain(double e1, double e2) {
  return sudodem::make<PolySuperellipsoid>(
      nlohmann::json{{"rxyz", {0.10, 0.05, 0.08, 0.15, 0.02, 0.04}}, {"eps", {e1, e2}}});
}

TEST(PolySuperellipsoidWall, DepthMatchesBruteForce) {
  // The deepest point behind the plane z = 0 over a dense sampling of the surface (the
  // octants' parametrisations, 400 x 200): the functor's depth is at least the sampled one
  // (1e-12) and within the sampling's resolution (1e-4 of the size) of it.
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> un(-1, 1);
  const double pi = std::numbers::pi;
  for (double sideSign : {1.0, -1.0}) {
    for (int trial = 0; trial < 10; ++trial) {
      auto s = grain(0.4 + 1.4 * (trial % 5) / 4.0, 1.6 - 1.2 * (trial % 3) / 2.0);
      Scene scene;
      auto wall = std::make_shared<PlaneShape>();
      wall->axis = 2;
      wall->sense = 0;
      scene.bodies.add(wall, 0, Vector3r::Zero());
      const Quaternionr q = Quaternionr(un(rng), un(rng), un(rng), un(rng)).normalized();
      // Mass centre 0.03 from the plane on the chosen side: overlapping for most turns.
      scene.bodies.add(s, 0, Vector3r(0.2, -0.1, sideSign * 0.03));
      scene.bodies.ori[1] = q;
      const Matrix3r R = q.toRotationMatrix();
      double deepest = -1e300;
      Vector3r deepestPoint = Vector3r::Zero();
      for (int i = 0; i < kGrid; ++i) {
        for (int j = 0; j <= kGrid / 2; ++j) {
          const Vector3r g = s->geometricSurfacePoint(-pi + 2 * pi * (i + 0.5) / kGrid, -pi / 2 + pi * j / (kGrid / 2));
          const Vector3r x = scene.bodies.pos[1] + R * (s->principalAxes().transpose() * (g - s->massCentre()));
          const double d = -sideSign * x.z();
          if (d > deepest) deepest = d, deepestPoint = x;
        }
      }
      Contact c;
      c.id1 = 0;
      c.id2 = 1;
      const auto ig2 = sudodem::make<Ig2_Wall_PolySuperellipsoid_PolySuperellipsoidGeom>();
      const bool touching = ig2->invoke(scene, c);
      // The sampling's resolution: 1e-4 of the size at 400 x 200 (the sanitizer build's
      // coarser 100 x 50 grid: 16 times that).
      const double res = 1e-4 * s->boundingRadius() * (400.0 / kGrid) * (400.0 / kGrid);
      if (deepest < -res) {
        EXPECT_FALSE(touching);
        continue;
      }
      if (deepest < res) continue;  // within the sampling's resolution of grazing
      ASSERT_TRUE(touching);
      const auto& g = static_cast<const PolySuperellipsoidGeom&>(*c.geom);
      EXPECT_GE(g.penetrationDepth, deepest - 1e-12);
      EXPECT_LE(g.penetrationDepth, deepest + res);
      EXPECT_EQ(g.normal, Vector3r(0, 0, sideSign));
      EXPECT_NEAR(g.point1.z(), 0, 1e-15);
      EXPECT_NEAR(-sideSign * g.point2.z(), g.penetrationDepth, 1e-12);
      EXPECT_LT((g.point2 - deepestPoint).norm(), 0.05 * s->boundingRadius());
    }
  }
}

TEST(PolySuperellipsoidWall, OneSidedWallIgnoresABodyBehindIt) {
  // sense +1: only the half-space z > 0 interacts; a body whose centre is 0.03 below the
  // plane (overlapping it by the lower half) touches it from the active side only.
  auto s = grain(1, 1);
  Scene scene;
  auto wall = std::make_shared<PlaneShape>();
  wall->axis = 2;
  wall->sense = 1;
  scene.bodies.add(wall, 0, Vector3r::Zero());
  scene.bodies.add(s, 0, Vector3r(0, 0, 0.5));  // far above: no contact
  const auto ig2 = sudodem::make<Ig2_Wall_PolySuperellipsoid_PolySuperellipsoidGeom>();
  Contact c;
  c.id1 = 0;
  c.id2 = 1;
  EXPECT_FALSE(ig2->invoke(scene, c));
  scene.bodies.pos[1] = Vector3r(0, 0, -1.0);  // wholly behind: no contact
  EXPECT_FALSE(ig2->invoke(scene, c));
  scene.bodies.pos[1] = Vector3r(0, 0, 0.01);  // the lower half below the plane: pushed up
  ASSERT_TRUE(ig2->invoke(scene, c));
  EXPECT_EQ(c.geom->normal, Vector3r(0, 0, 1));
}

TEST(PolySuperellipsoidIp2, WallContactTakesTheWallMaterialByShape) {
  Scene scene;
  auto mat = [](double kn, double ks, double phi, double bn) {
    return sudodem::make<PolySuperellipsoidMat>(nlohmann::json{
        {"density", 1000}, {"Kn", kn}, {"Ks", ks}, {"frictionAngle", phi}, {"betan", bn}, {"betas", 0.0}});
  };
  scene.materials = {mat(1e5, 7e4, 0.3, 0.1), mat(1e6, 7e5, 0.7, 0.0), mat(3e5, 1e5, 0.2, 0.3)};
  auto s = grain(1, 1);
  scene.bodies.add(s, 0, Vector3r::Zero());                               // id 0
  scene.bodies.add(std::make_shared<PlaneShape>(), 1, Vector3r::Zero());  // id 1
  scene.bodies.add(s, 2, Vector3r::Zero());                               // id 2
  const auto ip2 = sudodem::make<Ip2_PolySuperellipsoidMat_PolySuperellipsoidMat_PolySuperellipsoidPhys>();
  Contact wall;
  wall.id1 = 1;
  wall.id2 = 0;
  ip2->invoke(scene, *scene.materials[1], *scene.materials[0], wall);
  const auto& pw = static_cast<const PolySuperellipsoidPhys&>(*wall.phys);
  EXPECT_EQ(pw.kn, 1e6);
  EXPECT_EQ(pw.ks, 7e5);
  EXPECT_DOUBLE_EQ(pw.tangensOfFrictionAngle, std::tan(0.7));
  EXPECT_EQ(pw.betan, 0.1);
  Contact pair;
  pair.id1 = 0;
  pair.id2 = 2;
  ip2->invoke(scene, *scene.materials[0], *scene.materials[2], pair);
  const auto& pp = static_cast<const PolySuperellipsoidPhys&>(*pair.phys);
  EXPECT_DOUBLE_EQ(pp.kn, 2 * 1e5 * 3e5 / 4e5);
  EXPECT_DOUBLE_EQ(pp.ks, 2 * 7e4 * 1e5 / 1.7e5);
  EXPECT_DOUBLE_EQ(pp.tangensOfFrictionAngle, std::tan(0.2));
  EXPECT_EQ(pp.betan, 0.3);
}

TEST(PolySuperellipsoidGeom, StateSurvivesSaveAndLoad) {
  PolySuperellipsoidGeom g;
  g.point1 = Vector3r(1, 2, 3);
  g.point2 = Vector3r(-1, 0.5, 2);
  g.warmDirection = Vector3r(0, 0.6, 0.8);
  g.solverIterations = 7;
  g.normal = Vector3r(0, 0, 1);
  g.penetrationDepth = 1e-3;
  nlohmann::json out;
  g.saveState(out);
  PolySuperellipsoidGeom h;
  h.loadState(out);
  EXPECT_EQ(h.point1, g.point1);
  EXPECT_EQ(h.point2, g.point2);
  EXPECT_EQ(h.warmDirection, g.warmDirection);
  EXPECT_EQ(h.solverIterations, 7);
  EXPECT_EQ(h.normal, g.normal);
  EXPECT_EQ(h.penetrationDepth, g.penetrationDepth);
}

}  // namespace
}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
// Two-dimensional scenes (plugin superellipse2d) against closed forms:
// - a disk's oblique impact on a wall (linear springs kn, ks = kn/3, Coulomb friction, no
//   damping): in the sticking regime the tangential oscillator of the contact point (reduced
//   mass m/3 for a disk) completes half a period while the normal one does, so the
//   contact-point velocity reverses: v_t' = v_t/3, w' r = -(4/3) v_t; in the sliding regime
//   (v_t > 6 mu v_n) friction mu F_n acts throughout: v_t' = v_t - 2 mu v_n, w' r = -4 mu v_n
//   (1 - pi d/(4 r)), the torque's lever arm being r - d(t) with the peak overlap d;
// - a column of disks at rest: each overlap carries the weight above it, k m g / kn;
// - a superellipse resting on a wall sinks by m g / kn below its semi-axis ry;
// - nothing leaves the plane: z, vz, wx, wy stay exactly 0;
// - disks in a 2D scene move exactly as spheres in a 3D scene with the same masses and
//   moments, blocked z, X, Y and the same contact stiffnesses.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "TestKernel.hpp"

namespace sudodem::test {
namespace {

using nlohmann::json;

std::size_t touching(const Scene& s) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < s.contacts.size(); ++k) n += s.contacts[k].geom != nullptr ? 1 : 0;
  return n;
}

constexpr double kRho = 2650, kKn = 1e6, kR = 0.05, kThick = 0.1;

double diskMass() { return kRho * std::numbers::pi * kR * kR * kThick; }

json engines2d(double damping, const json& gravity, const json& bounders, const json& geometry) {
  return json::array({
      {{"type", "ForceResetter"}},
      {{"type", "InsertionSortCollider"}, {"bounders", bounders}, {"verletDist", 0.1 * kR}},
      {{"type", "InteractionLoop"},
       {"geometry", geometry},
       {"physics", {"Ip2_SuperellipseMat_SuperellipseMat_SuperellipsePhys"}},
       {"laws", {"SuperellipseLaw"}}},
      {{"type", "NewtonIntegrator"}, {"label", "newton"}, {"damping", damping}, {"gravity", gravity}},
  });
}

json diskEngines(double damping, const json& gravity) {
  return engines2d(damping, gravity, {"Bo1_Sphere_Aabb", "Bo1_Wall_Aabb"},
                   {"Ig2_Wall_Sphere_ScGeom", "Ig2_Sphere_Sphere_ScGeom"});
}

json material(double mu, double ksOverKn = 0.7) {
  return {{"type", "SuperellipseMat"},      {"label", "m"},    {"Kn", kKn},  {"Ks", ksOverKn * kKn},
          {"frictionAngle", std::atan(mu)}, {"density", kRho}, {"betan", 0}, {"betas", 0}};
}

json disk(double x, double y, const json& vel = {0, 0}) {
  return {{"shape", {{"type", "Disk"}, {"radius", kR}, {"thickness", kThick}}},
          {"pos", {x, y}},
          {"vel", vel},
          {"material", "m"}};
}

json ground() { return {{"shape", {{"type", "Wall"}, {"axis", 1}, {"sense", 1}}}, {"pos", {0, 0}}, {"material", "m"}}; }

struct Impact {
  double vt, wr;
};

/// A disk arriving on the ground at (vt, -vn), no gravity, no damping; its state after it left.
Impact obliqueImpact(double vt, double vn, double mu) {
  const double m = diskMass();
  const double tContact = std::numbers::pi * std::sqrt(m / kKn);
  const double dt = tContact / 4000;
  json scene = {{"sudodem", 1},
                {"dimension", 2},
                {"dt", dt},
                {"materials", {material(mu, 1.0 / 3.0)}},
                {"bodies", {ground(), disk(0, kR + 3 * vn * dt, {vt, -vn})}},
                {"engines", diskEngines(0, {0, 0})},
                {"run", {{"iterations", 20000}}}};
  auto sim = loadScene(scene, "impact");
  sim->setup();
  const auto& b = sim->scene.bodies;
  bool touched = false;
  for (int k = 0; k < 20000; ++k) {
    sim->step();
    const bool touching = b.pos[1].y() < kR;
    touched = touched || touching;
    if (touched && !touching && b.pos[1].y() > kR + 3 * vn * dt) break;
  }
  EXPECT_TRUE(touched);
  EXPECT_NEAR(b.vel[1].y(), vn, 1e-3 * vn) << "elastic normal rebound";
  return {b.vel[1].x(), b.angVel[1].z() * kR};
}

TEST(Disk2d, ObliqueImpactSticking) {
  // v_t = 1.5 mu v_n < 3 mu v_n: F_s / F_n = ks v_t / (kn v_n) stays below mu throughout.
  const double vn = 0.2, mu = 0.5, vt = 1.5 * mu * vn;
  const Impact out = obliqueImpact(vt, vn, mu);
  // Tolerance 1 % of v_t: the leapfrog resolves both oscillators with 4000 steps per contact;
  // the contact starts and ends within a step.
  EXPECT_NEAR(out.vt, vt / 3, 0.01 * vt);
  // The disk rolls forward (clockwise, w_z < 0) with the contact point's velocity reversed.
  EXPECT_NEAR(out.wr, -4.0 / 3.0 * vt, 0.01 * vt);
}

TEST(Disk2d, ObliqueImpactSliding) {
  const double vn = 0.2, mu = 0.3, vt = 10 * mu * vn;
  const Impact out = obliqueImpact(vt, vn, mu);
  EXPECT_NEAR(out.vt, vt - 2 * mu * vn, 0.01 * mu * vn);
  // The friction force acts at the wall plane, r - d(t) below the centre, d = d0 sin(w t)
  // (d0 = vn / w, w = sqrt(kn / m)): the lever arm lowers the angular impulse by
  // int F d dt / (r int F dt) = pi d0 / (4 r) (0.45 % here).
  const double d0 = vn / std::sqrt(kKn / diskMass());
  EXPECT_NEAR(out.wr, -4 * mu * vn * (1 - std::numbers::pi * d0 / (4 * kR)), 0.01 * mu * vn);
}

TEST(Disk2d, ColumnRestsWithOverlapsOfTheWeightAbove) {
  constexpr int kN = 5;
  const double g = 9.81, m = diskMass(), d = m * g / kKn;
  json bodies = json::array({ground()});
  // Touching without overlap at the start; local damping brings the column to rest.
  for (int k = 0; k < kN; ++k) bodies.push_back(disk(0, kR + k * 2 * kR));
  json scene = {{"sudodem", 1},
                {"dimension", 2},
                {"dt", 0.05 * std::sqrt(m / kKn)},
                {"materials", {material(0.5)}},
                {"bodies", bodies},
                {"engines", diskEngines(0.3, {0, -g})},
                {"run", {{"iterations", 40000}}}};
  auto sim = loadScene(scene, "column");
  sim->run();
  const auto& b = sim->scene.bodies;
  // The overlap below disk k carries the kN - k disks from k up.
  EXPECT_NEAR(kR - b.pos[1].y(), kN * d, 1e-6 * kN * d) << "on the ground";
  for (int k = 1; k < kN; ++k) {
    const double overlap =
        2 * kR - (b.pos[static_cast<std::size_t>(k + 1)].y() - b.pos[static_cast<std::size_t>(k)].y());
    EXPECT_NEAR(overlap, (kN - k) * d, 1e-6 * kN * d) << "between disks " << k - 1 << " and " << k;
  }
  for (std::size_t i = 1; i < b.size(); ++i) {
    EXPECT_EQ(b.pos[i].x(), 0.0) << "the column stays straight";
    EXPECT_LT(std::abs(b.vel[i].y()), 1e-9);
  }
}

TEST(Superellipse2d, RestsOnAWallAtTheAnalyticHeight) {
  // A superellipse's support function is a dual norm: h(n) = (|rx nx|^q + |ry ny|^q)^(1/q),
  // q = 2/(2 - eps). It comes to rest with the normal n* that minimises h (its centre then
  // lies straight above the contact point), at the height h(n*) - m g / kn. For eps <= 1
  // that is the long side down, h = ry; for eps > 1 (a diamond, whose tips are unstable) a
  // flank, with nx*^2 = u = r/(1 + r), r = (ry/rx)^(q/(p-1)), p = q/2.
  for (double eps : {0.5, 1.0, 1.5}) {
    const double rx = 0.06, ry = 0.04, g = 9.81;
    const double q = 2 / (2 - eps), p = q / 2;
    double u = 0;
    if (eps > 1) {
      const double r = std::pow(ry / rx, q / (p - 1));
      u = r / (1 + r);
    }
    const double hMin = std::pow(std::pow(rx, q) * std::pow(u, p) + std::pow(ry, q) * std::pow(1 - u, p), 1 / q);
    // Mass from the exact area 2 rx ry eps B(eps/2, eps/2 + 1).
    const double beta = std::exp(std::lgamma(eps / 2) + std::lgamma(eps / 2 + 1) - std::lgamma(eps + 1));
    const double m = kRho * 2 * rx * ry * eps * beta * kThick;
    const double dt = 0.1 * std::sqrt(m / kKn);
    // Tilted by 0.2 rad and slightly above the floor: it rocks onto its resting side and rests.
    const double a = 0.1;
    json scene = {{"sudodem", 1},
                  {"dimension", 2},
                  {"dt", dt},
                  {"materials", {material(0.5)}},
                  {"bodies",
                   {ground(),
                    {{"shape", {{"type", "Superellipse"}, {"rx", rx}, {"ry", ry}, {"eps", eps}, {"thickness", kThick}}},
                     {"pos", {0, 1.2 * rx}},
                     {"ori", {std::cos(a), 0, 0, std::sin(a)}},
                     {"material", "m"}}}},
                  {"engines", engines2d(0.3, {0, -g}, {"Bo1_Superellipse_Aabb", "Bo1_Wall_Aabb"},
                                        {"Ig2_Wall_Superellipse_SuperellipseGeom"})},
                  {"run", {{"iterations", 100000}}}};
    auto sim = loadScene(scene, "superellipse-rest");
    sim->run();
    const auto& b = sim->scene.bodies;
    EXPECT_NEAR(b.mass[1], m, 1e-12 * m) << "eps " << eps;
    // Tolerance 1e-6 of ry: far below the static sinking m g / kn (~5e-4 ry) and far above
    // what is left of the damped rocking after 100 000 steps (about 20 rocking periods).
    EXPECT_NEAR(b.pos[1].y(), hMin - m * g / kKn, 1e-6 * ry) << "eps " << eps;
    // The downward direction in the body frame: |x component| = sqrt(u), within 1e-4 rad.
    const Vector3r down = b.ori[1].conjugate() * Vector3r(0, -1, 0);
    EXPECT_NEAR(std::abs(down.x()), std::sqrt(u), 1e-4) << "eps " << eps << ": resting side";
    EXPECT_EQ(b.pos[1].z(), 0.0);
  }
}

TEST(Superellipse2d, NothingLeavesThePlane) {
  // Ellipses and disks dropped at random angles onto a floor between two walls, with
  // friction: every out-of-plane quantity stays exactly zero.
  json bodies =
      json::array({ground(),
                   {{"shape", {{"type", "Wall"}, {"axis", 0}, {"sense", 1}}}, {"pos", {-0.3, 0}}, {"material", "m"}},
                   {{"shape", {{"type", "Wall"}, {"axis", 0}, {"sense", -1}}}, {"pos", {0.3, 0}}, {"material", "m"}}});
  for (int k = 0; k < 24; ++k) {
    const double x = -0.225 + 0.15 * (k % 4), y = 0.08 + 0.15 * (k / 4);
    if (k % 3 == 0) {
      bodies.push_back(disk(x, y, {0.1 * (k % 5) - 0.2, -0.5}));
    } else {
      const double a = 0.37 * k;
      bodies.push_back(
          {{"shape",
            {{"type", "Superellipse"}, {"rx", 0.05}, {"ry", 0.03}, {"eps", 0.4 + 0.05 * k}, {"thickness", kThick}}},
           {"pos", {x, y}},
           {"ori", {std::cos(a / 2), 0, 0, std::sin(a / 2)}},
           {"angVel", {0, 0, 3.0 - 0.25 * k}},
           {"material", "m"}});
    }
  }
  json scene = {
      {"sudodem", 1},
      {"dimension", 2},
      {"dt", 2e-5},
      {"materials", {material(0.4)}},
      {"bodies", bodies},
      {"engines",
       engines2d(0.1, {0, -9.81}, {"Bo1_Superellipse_Aabb", "Bo1_Sphere_Aabb", "Bo1_Wall_Aabb"},
                 {"Ig2_Wall_Superellipse_SuperellipseGeom", "Ig2_Superellipse_Superellipse_SuperellipseGeom",
                  "Ig2_Sphere_Superellipse_SuperellipseGeom", "Ig2_Wall_Sphere_ScGeom", "Ig2_Sphere_Sphere_ScGeom"})},
      {"run", {{"iterations", 60000}}}};
  auto sim = loadScene(scene, "plane");
  sim->run();
  const auto& b = sim->scene.bodies;
  EXPECT_GT(touching(sim->scene), 10u) << "the bodies came into contact";
  for (std::size_t i = 0; i < b.size(); ++i) {
    EXPECT_EQ(b.pos[i].z(), 0.0) << i;
    EXPECT_EQ(b.vel[i].z(), 0.0) << i;
    EXPECT_EQ(b.angVel[i].x(), 0.0) << i;
    EXPECT_EQ(b.angVel[i].y(), 0.0) << i;
    EXPECT_EQ(b.ori[i].x(), 0.0) << i;
    EXPECT_EQ(b.ori[i].y(), 0.0) << i;
    EXPECT_TRUE(b.pos[i].allFinite());
    EXPECT_GT(b.pos[i].y(), -0.01) << "above the floor";
  }
}

TEST(Disk2d, SameTrajectoryAsSpheresWithBlockedDofsIn3d) {
  // A few disks with friction falling into a box and settling: the 2D scene and a 3D scene of spheres with
  // the disks' masses and moments, blocked z, X, Y, and the same material.
  double m = 0, j = 0;  // the disks' mass and polar moment, given to the spheres
  auto build = [&](bool threeD) {
    json bodies = json::array();
    auto wall = [&](int axis, int sense, double x, double y) {
      json p = threeD ? json{x, y, 0} : json{x, y};
      return json{{"shape", {{"type", "Wall"}, {"axis", axis}, {"sense", sense}}}, {"pos", p}, {"material", "m"}};
    };
    bodies.push_back(wall(1, 1, 0, 0));
    bodies.push_back(wall(0, 1, -0.2, 0));
    bodies.push_back(wall(0, -1, 0.2, 0));
    for (int k = 0; k < 8; ++k) {
      const double x = -0.15 + 0.3 * (k % 4) / 3.0 + 0.003 * k, y = 0.1 + 0.12 * (k / 4);
      const double vx = 0.3 * std::sin(k), vy = -0.2 * std::cos(k);
      if (threeD) {
        bodies.push_back({{"shape", {{"type", "Sphere"}, {"radius", kR}}},
                          {"pos", {x, y, 0}},
                          {"vel", {vx, vy, 0}},
                          {"mass", m},
                          {"inertia", {j, j, j}},
                          {"blockedDOFs", "zXY"},
                          {"material", "m"}});
      } else {
        bodies.push_back(disk(x, y, {vx, vy}));
      }
    }
    json scene = {{"sudodem", 1},
                  {"dt", 1e-5},
                  {"materials", {material(0.4)}},
                  {"bodies", bodies},
                  {"engines", diskEngines(0.3, threeD ? json{0, -9.81, 0} : json{0, -9.81})},
                  {"run", {{"iterations", 30000}}}};
    if (!threeD) scene["dimension"] = 2;
    return scene;
  };
  auto s2 = loadScene(build(false), "disks-2d");
  m = s2->scene.bodies.mass[3];
  j = s2->scene.bodies.inertia[3].z();
  EXPECT_NEAR(m, diskMass(), 1e-14 * m);
  EXPECT_NEAR(j, 0.5 * m * kR * kR, 1e-14 * j);
  auto s3 = loadScene(build(true), "spheres-3d");
  s2->run();
  s3->run();
  const auto &b2 = s2->scene.bodies, &b3 = s3->scene.bodies;
  ASSERT_EQ(b2.size(), b3.size());
  EXPECT_GT(touching(s2->scene), 3u);
  for (std::size_t i = 3; i < b2.size(); ++i) {
    EXPECT_EQ(b2.mass[i], b3.mass[i]);
    // To rounding: 1e-12 m over 30 000 steps of the same arithmetic.
    EXPECT_NEAR((b2.pos[i] - b3.pos[i]).norm(), 0, 1e-12) << i;
    EXPECT_NEAR(b2.angVel[i].z(), b3.angVel[i].z(), 1e-9) << i;
    EXPECT_EQ(b3.pos[i].z(), 0.0);
  }
}

}  // namespace
}  // namespace sudodem::test

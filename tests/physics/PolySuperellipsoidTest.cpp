// SPDX-License-Identifier: GPL-3.0-or-later
// Poly-superellipsoids in whole scenes (plugin polysuperellipsoid with dem-basic's walls and
// integrator):
// - a flat asymmetric grain dropped tilted on a wall comes to rest on its largest face: the
//   direction that ends pointing down is the local minimum of the support function about
//   the mass centre (the stable equilibrium: the mass centre as low as it goes) near the
//   short geometric axis;
// - the body's initial angular momentum is the FULL inertia tensor (products of inertia
//   included, docs/shapes/polysuperellipsoids.md) times the spin, and a torque-free grain
//   spun about a non-principal axis of the scene frame conserves angular momentum and
//   kinetic energy.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "TestKernel.hpp"
#include "sudodem/ConvexShape.hpp"

namespace sudodem::test {
namespace {

constexpr double kRho = 2650, kKn = 1e5;

nlohmann::json engines(double damping, double g) {
  return nlohmann::json::array({
      {{"type", "ForceResetter"}},
      {{"type", "InsertionSortCollider"}, {"verletDist", 0.002}},
      {{"type", "InteractionLoop"}},
      {{"type", "NewtonIntegrator"}, {"label", "newton"}, {"damping", damping}, {"gravity", {0, 0, -g}}},
  });
}

nlohmann::json grain(const std::array<double, 6>& r, double e1, double e2) {
  return {{"type", "PolySuperellipsoid"}, {"rxyz", r}, {"eps", {e1, e2}}};
}

/// The geometric frame of body i in the scene: body orientation times the inverse of the
/// shape's principal frame (docs/shapes/polysuperellipsoids.md, "Frames").
Matrix3r geometricFrame(const Simulation& sim, std::size_t i) {
  const auto& b = sim.scene.bodies;
  const Quaternionr pf = b.shape[i]->massProperties(1).principalFrame;
  return (b.ori[i] * pf.conjugate()).toRotationMatrix();
}

TEST(PolySuperellipsoidOnWall, FlatGrainComesToRestOnItsLargestFace) {
  // Semi-axes 0.1-0.12 in x and y, 0.02 / 0.03 in z: a flat, asymmetric grain (its
  // principal axes are turned from the geometric ones), dropped 2 cm above the wall turned
  // 35 degrees about an oblique horizontal axis.
  const std::array<double, 6> r{0.10, 0.08, 0.09, 0.12, 0.02, 0.03};
  const double tilt = 35 * std::numbers::pi / 180, g = 9.81;
  const Quaternionr q(AngleAxisr(tilt, Vector3r(1, 0.4, 0).normalized()));
  nlohmann::json doc = {
      {"sudodem", 1},
      {"dt", 1e-4},
      {"materials",
       {{{"type", "PolySuperellipsoidMat"},
         {"Kn", kKn},
         {"Ks", 0.7 * kKn},
         {"frictionAngle", 0.5},
         {"betan", 0.2},
         {"density", kRho}}}},
      {"bodies",
       {{{"shape", {{"type", "Wall"}, {"axis", 2}, {"sense", 1}}}, {"pos", {0, 0, 0}}},
        {{"shape", grain(r, 0.6, 0.6)}, {"pos", {0, 0, 0.14}}, {"ori", {q.w(), q.x(), q.y(), q.z()}}}}},
      {"engines", engines(0.3, g)},
      {"run", {{"iterations", 30000}}}};
  auto sim = loadScene(doc, "pse-rest");
  const auto& b = sim->scene.bodies;
  const auto& s = dynamic_cast<const ConvexShape&>(*b.shape[1]);
  // The start is above the wall and not already on the face.
  ASSERT_GT(b.pos[1].z(), s.supportValue(b.ori[1].conjugate() * Vector3r(0, 0, -1)) + 0.01);
  sim->run();
  // The stable rest direction: the local minimum of h(n) (local frame, about the mass
  // centre) reached by a descent on the sphere from the geometric -z and +z axes; the grain
  // rests on whichever face it fell on.
  const Matrix3r G = geometricFrame(*sim, 1);
  const Quaternionr pf = b.shape[1]->massProperties(1).principalFrame;
  auto descend = [&](Vector3r n) {
    for (double step = 0.05; step > 1e-9; step *= 0.5) {
      bool moved = true;
      while (moved) {
        moved = false;
        const Vector3r t1 = n.unitOrthogonal(), t2 = n.cross(t1);
        for (const Vector3r& d : {t1, Vector3r(-t1), t2, Vector3r(-t2)}) {
          const Vector3r m = (n + step * d).normalized();
          if (s.supportValue(m) < s.supportValue(n)) n = m, moved = true;
        }
      }
    }
    return n;
  };
  const Vector3r down = b.ori[1].conjugate() * Vector3r(0, 0, -1);  // local
  const Vector3r zLocal = pf.conjugate() * Vector3r::UnitZ();       // geometric z, local frame
  const Vector3r rest = down.dot(zLocal) < 0 ? descend(-zLocal) : descend(zLocal);
  const double angleToRest = std::atan2(down.cross(rest).norm(), down.dot(rest));
  const double angleToAxis = std::acos(std::min(1.0, std::abs(G.col(2).z())));
  std::printf("flat grain: rest direction %.2e rad from the equilibrium, short axis %.3f deg from the normal\n",
              angleToRest, angleToAxis * 180 / std::numbers::pi);
  // At rest (velocities decayed below 1e-5 m/s, 1e-4 rad/s in 3 s with damping 0.3) except
  // for a spin about the vertical: the one contact point lies below the mass centre, so
  // friction has no lever against it, and local damping does not act on a steady spin.
  // The down direction within 1e-5 rad of the equilibrium (the residual rocking; 1e-8 seen).
  EXPECT_LT(b.vel[1].norm(), 1e-5);
  EXPECT_LT(b.angVel[1].head<2>().norm(), 1e-4);
  std::printf("flat grain: spin about the vertical %.3g rad/s\n", b.angVel[1].z());
  EXPECT_LT(angleToRest, 1e-5);
  // The equilibrium lies near the short axis (the face is nearly flat at eps 0.6; the mass
  // centre's offset from the geometric centre tilts it slightly; 0.1 degrees seen): within 1 degree.
  EXPECT_LT(angleToAxis, std::numbers::pi / 180);
}

TEST(PolySuperellipsoidRotation, TorqueFreeGrainConservesMomentumAndEnergy) {
  // The example-4 grain (docs/shapes/polysuperellipsoids.md): its principal axes are turned
  // from the geometric ones, and the spin (3, 1, 10) rad/s of the scene frame is about none
  // of them.
  const std::array<double, 6> r{0.10, 0.05, 0.08, 0.15, 0.02, 0.04};
  const Quaternionr q(AngleAxisr(0.7, Vector3r(0.2, -0.5, 1).normalized()));
  const Vector3r w(3, 1, 10);
  nlohmann::json doc = {{"sudodem", 1},
                        {"dt", 1e-4},
                        {"materials", {{{"type", "PolySuperellipsoidMat"}, {"density", kRho}}}},
                        {"bodies",
                         {{{"shape", grain(r, 1, 1)},
                           {"pos", {0, 0, 0}},
                           {"ori", {q.w(), q.x(), q.y(), q.z()}},
                           {"angVel", {w.x(), w.y(), w.z()}}}}},
                        {"engines", engines(0.0, 0.0)},
                        {"run", {{"iterations", 10000}}}};
  auto sim = loadScene(doc, "pse-spin");
  const auto& b = sim->scene.bodies;
  // L0 = R I_geom R^T w with the full tensor about the mass centre (geometric frame), i.e. the
  // principal moments in the principal frame: independent of how the frame was chosen
  // (rounding, 1e-12 relative).
  const Matrix3r R = q.toRotationMatrix();
  const Vector3r I = b.inertia[0];
  const Matrix3r body = b.ori[0].toRotationMatrix();
  const Matrix3r Iscene = body * I.asDiagonal() * body.transpose();
  const Vector3r L0 = b.angMom[0];
  EXPECT_LT((L0 - Iscene * w).norm(), 1e-12 * L0.norm());
  // The products of inertia matter: the tensor's principal axes are not the geometric ones,
  // so the diagonal-only tensor (SudoDEM's) gives a different momentum (by > 1e-3).
  const Matrix3r G = R.transpose() * Iscene * R;  // back in the geometric frame
  const Matrix3r diagOnly = R * Matrix3r(G.diagonal().asDiagonal()) * R.transpose();
  EXPECT_GT((diagOnly * w - L0).norm(), 1e-3 * L0.norm());
  auto energy = [&] {
    const Vector3r Lb = b.ori[0].conjugate() * b.angMom[0];
    return 0.5 * (Lb.array().square() / b.inertia[0].array()).sum();
  };
  const double E0 = energy();
  sim->run();
  const double E1 = energy();
  // Relative drift over 10^4 steps (|w| dt = 1e-3 rad per step): below 1e-6, the criterion
  // of the superellipsoid test (tests/physics/SuperquadricsTest.cpp).
  EXPECT_LT((b.angMom[0] - L0).norm(), 1e-6 * L0.norm());
  EXPECT_LT(std::abs(E1 - E0), 1e-6 * E0);
  std::printf("torque-free grain: relative energy drift %.3g over 1e4 steps\n", std::abs(E1 - E0) / E0);
}

}  // namespace
}  // namespace sudodem::test

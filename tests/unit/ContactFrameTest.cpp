// SPDX-License-Identifier: GPL-3.0-or-later
// The incremental contact frame of the SDK (sudodem/ScGeom.hpp), the one every geometry
// shares: a rigid motion of a touching pair must not load the shear spring, and a stored
// shear force must turn with the pair (objectivity). Checked by stepping a pair of bodies
// the way the kernel does (frame update, then rotate the stored force and add -ks du) and
// comparing with the closed form of the rigid motion.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "sudodem/ScGeom.hpp"
#include "sudodem/Scene.hpp"
#include "sudodem/SphereShape.hpp"

namespace sudodem {
namespace {

/// Two unit-radius balls touching along x, moved as one rigid body spinning at w about
/// the axis through their midpoint. Each step: the kernel's order (integrate, then the
/// geometry update with the new positions and velocities), the stored force rotated and
/// loaded by -ks du.
struct RigidPair {
  Scene scene;
  ScGeom g;
  Vector3r w;
  Vector3r shear = Vector3r::Zero();
  Real ks = 1e4;

  RigidPair(const Vector3r& omega, Real dt) : w(omega) {
    scene.dt = dt;
    for (int i = 0; i < 2; ++i) {
      auto s = std::make_shared<SphereShape>();
      s->radius = 1;
      scene.bodies.add(s, 0, Vector3r(i == 0 ? -0.999 : 0.999, 0, 0));
      scene.bodies.angVel[static_cast<std::size_t>(i)] = w;
    }
    setVelocities();
    update(true);
  }
  void setVelocities() {
    for (std::size_t i = 0; i < 2; ++i) scene.bodies.vel[i] = w.cross(scene.bodies.pos[i]);
  }
  Vector3r normal() const { return (scene.bodies.pos[1] - scene.bodies.pos[0]).normalized(); }
  void update(bool isNew) {
    g.contactPoint = 0.5 * (scene.bodies.pos[0] + scene.bodies.pos[1]);
    g.penetrationDepth = 2 - (scene.bodies.pos[1] - scene.bodies.pos[0]).norm();
    g.precompute(scene, 0, 1, normal(), isNew);
    if (!isNew) g.rotate(shear);
    shear -= ks * g.shearInc;
  }
  /// One step of the rigid rotation (exact positions, so only the frame's error remains).
  void step() {
    const Real angle = w.norm() * scene.dt;
    const AngleAxisr r(angle, w.normalized());
    for (std::size_t i = 0; i < 2; ++i) scene.bodies.pos[i] = r * scene.bodies.pos[i];
    setVelocities();
    update(false);
  }
};

constexpr Real kDt = 1e-4;
constexpr int kSteps = 1000;  // 0.1 rad in all at |w| = 1 rad/s

TEST(ContactFrame, RigidRotationOfATouchingPairCreatesNoShear) {
  // Rolling of the pair as a whole (about z, perpendicular to the normal): the surfaces do
  // not slip, so the shear force stays zero to rounding.
  RigidPair p(Vector3r(0, 0, 1), kDt);
  for (int k = 0; k < kSteps; ++k) p.step();
  EXPECT_LT(p.shear.norm(), 1e-9) << "shear force " << p.shear.transpose();
  // The frame turned with the pair: the normal is the rotated x axis.
  EXPECT_NEAR(p.g.normal.dot(Vector3r(std::cos(0.1), std::sin(0.1), 0)), 1.0, 1e-12);
}

TEST(ContactFrame, PureTwistCreatesNoShear) {
  // Both bodies spin about the normal (the x axis through both centres): the contact point
  // is on the axis, so its surfaces do not move relative to each other.
  RigidPair p(Vector3r(1, 0, 0), kDt);
  for (int k = 0; k < kSteps; ++k) p.step();
  EXPECT_LT(p.shear.norm(), 1e-9) << "shear force " << p.shear.transpose();
}

/// A stored shear force f0 (perpendicular to the normal) under a rigid rotation of the
/// pair by 0.1 rad about `axis` must end as the rotated f0. Each step's small-angle
/// rotation errs by O(dtheta^2) in magnitude (re-projection removes the normal part):
/// over 1000 steps of 1e-4 rad, 1000 * 1e-8 / 2 = 5e-6 of |f0|; tolerance 2e-5 |f0|. A
/// missing twist, or one of the wrong sign, errs by ~0.1 |f0|.
void expectObjective(const Vector3r& axis, const Vector3r& f0) {
  RigidPair p(axis.normalized(), kDt);  // 1 rad/s: 0.1 rad in all
  p.shear = f0;
  for (int k = 0; k < kSteps; ++k) p.step();
  const Vector3r expected = AngleAxisr(0.1, axis.normalized()) * f0;
  EXPECT_LT((p.shear - expected).norm(), 2e-5 * f0.norm())
      << "axis " << axis.transpose() << ": got " << p.shear.transpose() << ", expected " << expected.transpose();
  EXPECT_LT(std::abs(p.shear.dot(p.g.normal)), 1e-12 * f0.norm()) << "the force left the tangent plane";
}

TEST(ContactFrame, ShearSpringIsObjectiveUnderRigidRotation) {
  expectObjective(Vector3r(0, 0, 1), Vector3r(0, 3, 0));   // rolling, force in the plane of rotation
  expectObjective(Vector3r(0, 0, 1), Vector3r(0, 0, 3));   // rolling, force along the axis
  expectObjective(Vector3r(1, 0, 0), Vector3r(0, 2, 1));   // twist about the normal
  expectObjective(Vector3r(1, 2, 3), Vector3r(0, -1, 2));  // a general rotation
}

}  // namespace
}  // namespace sudodem

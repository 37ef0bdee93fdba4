// SPDX-License-Identifier: GPL-3.0-or-later
#include "Law2_HertzGeom_HertzMindlinPhys.hpp"

#include <cmath>

#include "HertzGeom.hpp"
#include "HertzMindlinPhys.hpp"

namespace hertzmindlin {

using namespace sudodem;

Law2_HertzGeom_HertzMindlinPhys::Law2_HertzGeom_HertzMindlinPhys(const Params& p)
    : LawFunctor(p), shear(p.boolean("shear")) {}

Schema Law2_HertzGeom_HertzMindlinPhys::schema() {
  Schema s = Component::baseSchema();
  s.boolean("shear", true, "compute the tangential (Mindlin) force; false: frictionless Hertz contacts");
  return s;
}

bool Law2_HertzGeom_HertzMindlinPhys::go(const Scene& scene, Contact& c) const {
  auto& g = static_cast<HertzGeom&>(*c.geom);
  auto& p = static_cast<HertzMindlinPhys&>(*c.phys);
  const Real depth = g.penetrationDepth;
  if (depth <= 0) return false;
  p.updateStiffness(depth);

  // Normal: Hertz's elastic force plus a dashpot c = 2 sqrt(5/6) beta sqrt(Sn m*), with
  // Sn = kn = 2 E* sqrt(R* d) (Tsuji et al.); the sum never pulls the bodies together.
  Real fn = p.normalElasticForce(depth);
  if (p.dampingRatio > 0) {
    const Real dashpot = 2 * std::sqrt(5.0 / 6.0) * p.dampingRatio * std::sqrt(p.kn * p.effectiveMass);
    fn -= dashpot * g.normalVelocity;
    if (fn < 0) fn = 0;
  }
  p.normalForce = fn * g.normal;

  // Shear: the force kept from the last step, carried into the current contact plane,
  // loaded by the tangent stiffness times this step's tangential displacement, and capped
  // by Coulomb friction (sliding).
  Vector3r& fs = p.shearForce;
  if (shear) {
    g.rotateIntoPlane(fs);
    fs -= p.ks * g.shearIncrement;
    const Real maxFs = p.tangensOfFrictionAngle * fn;
    const Real fsNorm = fs.norm();
    if (fsNorm > maxFs) fs *= fsNorm > 0 ? maxFs / fsNorm : 0.0;
  } else {
    fs.setZero();
  }

  // What the kernel sums: the force on body 1 (body 2 gets the opposite) and the torque
  // on each body about its centre, both acting at the contact point.
  const Vector3r f1 = -(p.normalForce + fs);
  const auto& pos = scene.bodies.pos;
  p.force = f1;
  p.torque1 = (g.contactPoint - pos[static_cast<std::size_t>(c.id1)]).cross(f1);
  p.torque2 = (g.contactPoint - pos[static_cast<std::size_t>(c.id2)]).cross(-f1);
  return true;
}

}  // namespace hertzmindlin

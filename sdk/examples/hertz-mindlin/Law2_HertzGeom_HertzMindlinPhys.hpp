// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cmath>

#include "HertzGeom.hpp"
#include "HertzMindlinPhys.hpp"
#include "sudodem/Functors.hpp"

namespace hertzmindlin {

/// The Hertz-Mindlin contact law (no-slip Mindlin with a Coulomb cap):
///   normal   Fn = (4/3) E* sqrt(R*) d^(3/2)  (+ viscous damping when restitution < 1)
///   shear    Fs <- rotate(Fs) - ks dUs,  ks = 8 G* sqrt(R* d),  |Fs| <= tan(phi) |Fn|
/// The forces stored in the physics are those on body 2; body 1 gets -(Fn + Fs).
class Law2_HertzGeom_HertzMindlinPhys final : public LawFor<HertzGeom, HertzMindlinPhys> {
 public:
  static constexpr const char* kTypeName = "Law2_HertzGeom_HertzMindlinPhys";
  static constexpr const char* kTypeDoc =
      "Hertz normal force (4/3) E* sqrt(R*) d^(3/2), incremental Mindlin shear with ks = 8 G* sqrt(R* d) capped "
      "by Coulomb friction, optional restitution damping; ends on separation.";
  static void declare(Declaration<Law2_HertzGeom_HertzMindlinPhys>& d) {
    d.boolean("shear", &Law2_HertzGeom_HertzMindlinPhys::shear, true,
              "compute the tangential (Mindlin) force; false: frictionless Hertz contacts");
  }

  bool go(const Scene& scene, HertzGeom& g, HertzMindlinPhys& p, Contact& c) const override {
    const Real depth = g.penetrationDepth;
    if (depth <= 0) return false;
    // R* is the geometry's: the law is the functor that sees both typed.
    p.effectiveRadius = g.effectiveRadius;
    p.updateStiffness(depth);
    // Normal: Hertz's elastic force plus a dashpot c = 2 sqrt(5/6) beta sqrt(Sn m*), with
    // Sn = kn = 2 E* sqrt(R* d) (Tsuji et al.); the sum never pulls the bodies together.
    Real fn = p.normalElasticForce(depth);
    if (p.dampingRatio > 0) {
      const Real dashpot = 2 * std::sqrt(5.0 / 6.0) * p.dampingRatio * std::sqrt(p.kn * p.effectiveMass);
      fn -= dashpot * g.relativeVn.dot(g.normal);
      if (fn < 0) fn = 0;
    }
    p.normalForce = fn * g.normal;
    // Shear: the force kept from the last step, carried into the current contact plane,
    // loaded by the tangent stiffness times this step's tangential displacement, and capped
    // by Coulomb friction (sliding).
    Vector3r& fs = p.shearForce;
    if (shear) {
      g.rotate(fs);
      fs -= p.ks * g.shearInc;
      const Real maxFs = p.tangensOfFrictionAngle * fn, fsNorm = fs.norm();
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

  bool shear = true;
};

}  // namespace hertzmindlin

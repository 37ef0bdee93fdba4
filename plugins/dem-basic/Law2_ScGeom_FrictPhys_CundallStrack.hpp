// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cmath>

#include "sudodem/FrictPhys.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/ScGeom.hpp"

namespace sudodem {

/// Linear spring normal force, incremental shear spring with a Coulomb cap.
class Law2_ScGeom_FrictPhys_CundallStrack final : public LawFor<ScGeom, FrictPhys> {
 public:
  static constexpr const char* kTypeName = "Law2_ScGeom_FrictPhys_CundallStrack";
  static constexpr const char* kTypeDoc =
      "Linear normal spring, incremental shear spring capped by Coulomb friction; ends on separation.";
  static void declare(Declaration<Law2_ScGeom_FrictPhys_CundallStrack>& d) {
    d.boolean("neverErase", &Law2_ScGeom_FrictPhys_CundallStrack::neverErase, false,
              "keep separated contacts (with zero force) instead of ending them");
  }
  bool go(const Scene& scene, ScGeom& g, FrictPhys& p, Contact& c) const override;

  bool neverErase = false;

  /// What go() does; inline, so that the fused sphere step (Ig2_Sphere_Sphere_ScGeom::fuse)
  /// runs the same operations within its own body.
  [[gnu::always_inline]] bool step(const Scene& scene, const ScGeom& g, FrictPhys& p, const Contact& c) const {
    if (g.penetrationDepth < 0) {
      if (!neverErase) return false;
      p.normalForce.setZero();
      p.shearForce.setZero();
      p.force.setZero();
      p.torque1.setZero();
      p.torque2.setZero();
      return true;
    }
    applyForces(scene, c, g, p);
    return true;
  }

  /// The elastic-frictional step shared with RollingResistanceLaw: updates the phys
  /// forces and writes the contact's force and torques.
  [[gnu::always_inline]] static void applyForces(const Scene& scene, const Contact& c, const ScGeom& g, FrictPhys& p) {
    // On local copies, written back whole: updated in the physics object component by
    // component and read back as vectors, the forces waited on failed store-to-load
    // forwarding. The arithmetic is the same, operation for operation.
    const Real depth = g.penetrationDepth > 0 ? g.penetrationDepth : 0;
    const Vector3r fn = (p.kn * depth) * g.normal;
    Vector3r fs = p.shearForce;
    g.rotate(fs);
    fs -= p.ks * g.shearInc;
    const Real maxFs2 = fn.squaredNorm() * p.tangensOfFrictionAngle * p.tangensOfFrictionAngle;
    const Real fs2 = fs.squaredNorm();
    if (fs2 > maxFs2) fs *= fs2 > 0 ? std::sqrt(maxFs2 / fs2) : 0.0;
    // Body 1 is pushed back along -n; both feel the force at the contact point.
    const Vector3r f1 = -(fn + fs);
    const auto& pos = scene.bodies.pos;
    p.normalForce = fn;
    p.shearForce = fs;
    p.force = f1;
    p.torque1 = (g.contactPoint - pos[static_cast<std::size_t>(c.id1)]).cross(f1);
    p.torque2 = (g.contactPoint - pos[static_cast<std::size_t>(c.id2)]).cross(-f1);
  }
};

}  // namespace sudodem

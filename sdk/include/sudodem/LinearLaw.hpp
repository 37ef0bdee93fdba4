// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cmath>
#include <string>

#include "sudodem/Contact.hpp"
#include "sudodem/FrictPhys.hpp"
#include "sudodem/Log.hpp"
#include "sudodem/ScGeom.hpp"
#include "sudodem/Scene.hpp"

namespace sudodem {

/// SudoDEM's linear spring-dashpot-Coulomb law for non-spherical particles, the one every
/// shape family shares (docs/design.md, "The linear law"): normal spring kn * depth, a
/// normal dashpot of betan times critical damping that may cancel the spring but never
/// pulls, an incremental shear spring carried with the contact frame (a new touch starts
/// from zero), a Coulomb cap on the damped normal force, and a shear dashpot of betas
/// while sticking (not stored). A non-finite force is zeroed with a warning. Writes the
/// physics' normalForce, shearForce (elastic, capped), force on body 1 and both torques,
/// applied at the contact point.
inline void linearSpringDashpotCoulomb(const Scene& scene, const Contact& c, const ScGeom& g, FrictPhys& p, Real betan,
                                       Real betas) {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Vector3r& n = g.normal;
  Vector3r fn = (p.kn * g.penetrationDepth) * n;  // on body 2
  Vector3r fs = g.isShearNew ? Vector3r::Zero() : p.shearForce;
  if (!g.isShearNew) g.rotate(fs);
  fs -= p.ks * g.shearInc;

  constexpr Real kDampingOn = 1e-5;
  const bool damped = betan > kDampingOn || betas > kDampingOn;
  Real cs = 0;
  if (damped) {
    const bool dyn1 = !b.isFixed(c.id1), dyn2 = !b.isFixed(c.id2);
    const Real m1 = b.mass[i1], m2 = b.mass[i2];
    const Real mbar = (!dyn1 && dyn2) ? m2 : (dyn1 && !dyn2) ? m1 : m1 * m2 / (m1 + m2);
    const Real cn = 2 * betan * std::sqrt(mbar * p.kn);
    cs = 2 * betas * std::sqrt(mbar * p.ks);
    const Vector3r fnv = cn * g.relativeVn;
    if ((fn - fnv).dot(n) < 0)
      fn.setZero();
    else
      fn -= fnv;
  }
  const Real tanPhi = p.tangensOfFrictionAngle;
  const Real maxFs2 = fn.squaredNorm() * tanPhi * tanPhi;
  const Real fs2 = fs.squaredNorm();
  Vector3r fsv = Vector3r::Zero();
  if (fs2 > maxFs2) {
    fs *= std::sqrt(maxFs2 / fs2);  // sliding (fs2 > 0 here)
  } else if (damped) {
    fsv = cs * g.relativeVs;
  }
  if (!fn.allFinite() || !fs.allFinite()) {
    log::warn("non-finite contact force in contact (" + std::to_string(c.id1) + ", " + std::to_string(c.id2) +
              ") at step " + std::to_string(scene.iter) + "; force set to zero");
    fn.setZero();
    fs.setZero();
    fsv.setZero();
  }
  const Vector3r f1 = -fn - fs + fsv;
  p.normalForce = fn;
  p.shearForce = fs;
  p.force = f1;
  p.torque1 = (g.contactPoint - b.pos[i1]).cross(f1);
  p.torque2 = (g.contactPoint - b.pos[i2]).cross(-f1);
}

}  // namespace sudodem

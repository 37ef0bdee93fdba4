// SPDX-License-Identifier: GPL-3.0-or-later
#include "SuperquadricsLaw.hpp"

#include <cmath>
#include <string>

#include "SuperquadricsGeom.hpp"
#include "SuperquadricsPhys.hpp"
#include "sudodem/Log.hpp"

namespace sudodem {

Schema SuperquadricsLaw::schema() {
  Schema s = Component::baseSchema();
  s.boolean("traceEnergy", false, "accepted for SudoDEM compatibility; no energy is traced (as in SudoDEM)");
  return s;
}

void SuperquadricsLaw::applyForces(const Scene& scene, const Contact& c, const SuperquadricsGeom& g,
                                   SuperquadricsPhys& p) {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Vector3r& n = g.normal;
  // Force on body 2 along the normal.
  Vector3r fn = (p.kn * g.penetrationDepth) * n;
  Vector3r fs = g.isShearNew ? Vector3r::Zero() : p.shearForce;
  if (!g.isShearNew) g.rotate(fs);
  fs -= p.ks * g.shearInc;

  constexpr Real kDampingOn = 1e-5;
  const bool damped = p.betan > kDampingOn || p.betas > kDampingOn;
  Real cs = 0;
  if (damped) {
    const bool dyn1 = !b.isFixed(c.id1), dyn2 = !b.isFixed(c.id2);
    const Real m1 = b.mass[i1], m2 = b.mass[i2];
    const Real mbar = (!dyn1 && dyn2) ? m2 : (dyn1 && !dyn2) ? m1 : m1 * m2 / (m1 + m2);
    const Real cn = 2 * p.betan * std::sqrt(mbar * p.kn);
    cs = 2 * p.betas * std::sqrt(mbar * p.ks);
    const Vector3r fnv = cn * g.relativeVn;
    // The dashpot may cancel the spring but never pull the bodies together.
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
    fsv = cs * g.relativeVs;  // viscous shear force while sticking; not stored
  }
  if (!fn.allFinite() || !fs.allFinite()) {
    log::warn("SuperquadricsLaw: non-finite force in contact (" + std::to_string(c.id1) + ", " + std::to_string(c.id2) +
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

bool SuperquadricsLaw::go(const Scene& scene, Contact& c) const {
  auto& g = static_cast<SuperquadricsGeom&>(*c.geom);
  auto& p = static_cast<SuperquadricsPhys&>(*c.phys);
  if (!(g.penetrationDepth > 0)) return false;
  applyForces(scene, c, g, p);
  return true;
}

}  // namespace sudodem

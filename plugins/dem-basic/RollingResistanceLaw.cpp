// SPDX-License-Identifier: GPL-3.0-or-later
#include "RollingResistanceLaw.hpp"

#include "Law2_ScGeom_FrictPhys_CundallStrack.hpp"

namespace sudodem {

namespace {
void capMoment(Vector3r& m, Real limitPerForce, Real fn) {
  if (limitPerForce < 0) return;
  const Real cap = limitPerForce * fn;
  const Real n = m.norm();
  if (n > cap) m *= n > 0 ? cap / n : 0.0;
}
}  // namespace

bool RollingResistanceLaw::go(const Scene& scene, ScGeom& g, RolFrictPhys& p, Contact& c) const {
  // Unlike SudoDEM, which keeps separated sphere contacts forever (with their bending
  // moment), the contact ends when the spheres separate, as in Cundall-Strack.
  if (g.penetrationDepth < 0) return false;
  Law2_ScGeom_FrictPhys_CundallStrack::applyForces(scene, c, g, p);
  if (!useRollingResistance) return true;
  const auto& w = scene.bodies.angVel;
  const Vector3r wRel = w[static_cast<std::size_t>(c.id2)] - w[static_cast<std::size_t>(c.id1)];
  const Vector3r wTwist = g.normal.dot(wRel) * g.normal;
  const Vector3r wBend = wRel - wTwist;
  // Moments turn with the frame unprojected: the twisting moment lies along the normal.
  g.turn(p.momentBending);
  g.turn(p.momentTwist);
  p.momentBending -= (p.kr * scene.dt) * wBend;
  p.momentTwist -= (p.ktw * scene.dt) * wTwist;
  const Real fn = p.normalForce.norm();
  capMoment(p.momentBending, p.maxRollPl, fn);
  capMoment(p.momentTwist, p.maxTwistPl, fn);
  const Vector3r m = p.momentBending + p.momentTwist;
  p.torque1 -= m;
  p.torque2 += m;
  return true;
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "GJKParticleLaw.hpp"

#include <algorithm>
#include <cmath>
#include <typeinfo>

#include "GJKParticleGeom.hpp"
#include "sudodem/LinearLaw.hpp"

namespace sudodem {

void GJKParticleLaw::declare(Declaration<GJKParticleLaw>& d) {
  d.ignored("traceEnergy", ParamType::Bool, false,
            "accepted for SudoDEM compatibility; no energy is traced (as in SudoDEM)");
}

bool GJKParticleLaw::go(const Scene& scene, ScGeom& g, GJKParticlePhys& p, Contact& c) const {
  if (!(g.penetrationDepth > 0)) return false;
  linearSpringDashpotCoulomb(scene, c, g, p, p.betan, p.betas);
  // A face resting on a face (or a wall) touches over an area, whose friction resists a turn
  // about the normal; the single force point cannot (its relative velocity is zero under such
  // a turn), and a grain that landed spinning would spin on undamped for ever. An incremental
  // twisting spring of the shear stiffness over the area's polar moment, ks r^2, capped by
  // Coulomb at mu |Fn| r (r: twistRadius, the r.m.s. arm of the touching area). A point
  // contact (r = 0) has none.
  // A comparison of type_info, cheaper than a dynamic cast on every contact and step; other
  // families' geometries (mixed pairs) carry no twist arm.
  const Real r = typeid(g) == typeid(GJKParticleGeom) ? static_cast<const GJKParticleGeom&>(g).twistRadius : 0;
  if (!(r > 0) || g.isShearNew) {
    p.twistTorque = 0;
    if (!(r > 0)) return true;
  }
  const auto& b = scene.bodies;
  const Real turn =
      (b.angVel[static_cast<std::size_t>(c.id2)] - b.angVel[static_cast<std::size_t>(c.id1)]).dot(g.normal) * scene.dt;
  const Real cap = p.tangensOfFrictionAngle * p.normalForce.norm() * r;
  p.twistTorque = std::clamp(p.twistTorque - p.ks * r * r * turn, -cap, cap);
  p.torque2 += p.twistTorque * g.normal;
  p.torque1 -= p.twistTorque * g.normal;
  return true;
}

}  // namespace sudodem

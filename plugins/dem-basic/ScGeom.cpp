// SPDX-License-Identifier: GPL-3.0-or-later
#include "ScGeom.hpp"

namespace sudodem {

void ScGeom::precompute(const Scene& scene, BodyId id1, BodyId id2, const Vector3r& newNormal, bool isNew,
                        bool avoidRatcheting) {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(id1), i2 = static_cast<std::size_t>(id2);
  const Vector3r& w1 = b.angVel[i1];
  const Vector3r& w2 = b.angVel[i2];
  if (isNew) {
    orthonormalAxis.setZero();
    twistAxis.setZero();
  } else {
    orthonormalAxis = normal.cross(newNormal);
    twistAxis = (0.5 * scene.dt * normal.dot(w1 + w2)) * normal;
  }
  normal = newNormal;
  Vector3r relVel;
  if (avoidRatcheting) {
    // Velocities at the contact evaluated with the undeformed radii, scaled so that a
    // pure rolling cycle returns the shear displacement to zero (no granular ratcheting).
    const Real alpha = (radius1 + radius2) / (radius1 + radius2 - penetrationDepth);
    relVel = alpha * (b.vel[i2] - b.vel[i1]) + w2.cross(-radius2 * normal) - w1.cross(radius1 * normal);
  } else {
    relVel = (b.vel[i2] + w2.cross(contactPoint - b.pos[i2])) - (b.vel[i1] + w1.cross(contactPoint - b.pos[i1]));
  }
  shearInc = scene.dt * (relVel - normal.dot(relVel) * normal);
}

}  // namespace sudodem

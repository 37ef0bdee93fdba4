// SPDX-License-Identifier: GPL-3.0-or-later
#include "SuperquadricsGeom.hpp"

namespace sudodem {

void SuperquadricsGeom::precompute(const Scene& scene, BodyId id1, BodyId id2, const Vector3r& newNormal, bool isNew) {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(id1), i2 = static_cast<std::size_t>(id2);
  const Vector3r& w1 = b.angVel[i1];
  const Vector3r& w2 = b.angVel[i2];
  if (isNew) {
    orthonormalAxis.setZero();
    twistAxis.setZero();
  } else {
    orthonormalAxis = normal.cross(newNormal);
    twistAxis = (0.5 * scene.dt * newNormal.dot(w1 + w2)) * newNormal;
  }
  isShearNew = isNew;
  normal = newNormal;
  const Vector3r relVel =
      (b.vel[i2] + w2.cross(contactPoint - b.pos[i2])) - (b.vel[i1] + w1.cross(contactPoint - b.pos[i1]));
  relativeVn = normal.dot(relVel) * normal;
  relativeVs = relVel - relativeVn;
  shearInc = scene.dt * relativeVs;
}

}  // namespace sudodem

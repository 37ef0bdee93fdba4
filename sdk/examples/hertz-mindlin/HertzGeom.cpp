// SPDX-License-Identifier: GPL-3.0-or-later
#include "HertzGeom.hpp"

namespace hertzmindlin {

using namespace sudodem;

void HertzGeom::update(const Scene& scene, BodyId id1, BodyId id2, const Vector3r& newNormal, bool isNew) {
  const BodyStore& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(id1), i2 = static_cast<std::size_t>(id2);
  previousNormal_ = isNew ? newNormal : normal;
  normal = newNormal;
  twistAngle_ = isNew ? 0.0 : 0.5 * scene.dt * normal.dot(b.angVel[i1] + b.angVel[i2]);
  // Velocity of each body's material point at the contact point.
  const Vector3r v1 = b.vel[i1] + b.angVel[i1].cross(contactPoint - b.pos[i1]);
  const Vector3r v2 = b.vel[i2] + b.angVel[i2].cross(contactPoint - b.pos[i2]);
  const Vector3r rel = v2 - v1;
  normalVelocity = rel.dot(normal);
  shearIncrement = scene.dt * (rel - normalVelocity * normal);
}

void HertzGeom::rotateIntoPlane(Vector3r& v) const {
  // Small rotation taking the previous normal onto the current one: axis n_old x n_new,
  // angle |n_old x n_new|; then the twist about the normal.
  const Vector3r tilt = previousNormal_.cross(normal);
  v += tilt.cross(v);
  v += twistAngle_ * normal.cross(v);
  v -= v.dot(normal) * normal;
}

}  // namespace hertzmindlin

// SPDX-License-Identifier: GPL-3.0-or-later
#include "Bo1_Superquadrics_Aabb.hpp"

namespace sudodem {

void Bo1_Superquadrics_Aabb::go(Scene& scene, BodyId id, const Superquadrics& s) const {
  auto& b = scene.bodies;
  const auto i = static_cast<std::size_t>(id);
  const Matrix3r R = b.ori[i].toRotationMatrix();
  // Row k of R is R^T e_k: the global axis in local coordinates. The shape is centrally
  // symmetric, so the box is centred on the body.
  const Vector3r h = s.supportValues(R);
  b.aabbMin[i] = b.pos[i] - h;
  b.aabbMax[i] = b.pos[i] + h;
}

}  // namespace sudodem

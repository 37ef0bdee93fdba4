// SPDX-License-Identifier: GPL-3.0-or-later
#include "Bo1_Superellipse_Aabb.hpp"

namespace sudodem {

void Bo1_Superellipse_Aabb::go(Scene& scene, BodyId id, const Superellipse& s) const {
  auto& b = scene.bodies;
  const auto i = static_cast<std::size_t>(id);
  Vector3r half = Vector3r::Zero();
  if (exact) {
    const Matrix3r R = b.ori[i].toRotationMatrix();
    // Row k of R is the global axis k in local coordinates; the shape is centrally
    // symmetric, so one support value per axis gives both sides.
    for (int k = 0; k < 3; ++k) half[k] = s.supportValue(R.row(k).transpose());
  } else {
    half[0] = half[1] = s.boundingRadius();
  }
  b.aabbMin[i] = b.pos[i] - half;
  b.aabbMax[i] = b.pos[i] + half;
}

}  // namespace sudodem

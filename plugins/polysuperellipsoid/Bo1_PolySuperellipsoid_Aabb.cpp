// SPDX-License-Identifier: GPL-3.0-or-later
#include "Bo1_PolySuperellipsoid_Aabb.hpp"

namespace sudodem {

void Bo1_PolySuperellipsoid_Aabb::go(Scene& scene, BodyId id, const PolySuperellipsoid& s) const {
  auto& b = scene.bodies;
  const auto i = static_cast<std::size_t>(id);
  const Matrix3r R = b.ori[i].toRotationMatrix();
  for (int k = 0; k < 3; ++k) {
    // Row k of R is R^T e_k: the global axis in local coordinates.
    const Vector3r n = R.row(k).transpose();
    b.aabbMax[i][k] = b.pos[i][k] + s.supportValue(n);
    b.aabbMin[i][k] = b.pos[i][k] - s.supportValue(-n);
  }
}

}  // namespace sudodem

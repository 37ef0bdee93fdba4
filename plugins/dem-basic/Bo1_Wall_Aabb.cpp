// SPDX-License-Identifier: GPL-3.0-or-later
#include "Bo1_Wall_Aabb.hpp"

#include <limits>

#include "Wall.hpp"

namespace sudodem {

void Bo1_Wall_Aabb::go(Scene& scene, BodyId id) const {
  auto& b = scene.bodies;
  const auto i = static_cast<std::size_t>(id);
  const int axis = static_cast<const Wall&>(*b.shape[i]).axis;
  constexpr Real inf = std::numeric_limits<Real>::infinity();
  b.aabbMin[i] = Vector3r::Constant(-inf);
  b.aabbMax[i] = Vector3r::Constant(inf);
  b.aabbMin[i][axis] = b.aabbMax[i][axis] = b.pos[i][axis];
}

}  // namespace sudodem

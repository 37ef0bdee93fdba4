// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <limits>

#include "sudodem/Functors.hpp"
#include "sudodem/PlaneShape.hpp"

namespace sudodem {

class Bo1_Wall_Aabb final : public Bo1For<PlaneShape> {
 public:
  static constexpr const char* kTypeName = "Bo1_Wall_Aabb";
  static constexpr const char* kTypeDoc = "Box of a wall: infinite except along its normal.";
  void go(Scene& scene, BodyId id, const PlaneShape& wall) const override {
    auto& b = scene.bodies;
    const auto i = static_cast<std::size_t>(id);
    constexpr Real inf = std::numeric_limits<Real>::infinity();
    b.aabbMin[i] = Vector3r::Constant(-inf);
    b.aabbMax[i] = Vector3r::Constant(inf);
    b.aabbMin[i][wall.axis] = b.aabbMax[i][wall.axis] = b.pos[i][wall.axis];
  }
};

}  // namespace sudodem

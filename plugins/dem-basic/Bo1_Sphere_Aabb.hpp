// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Functors.hpp"
#include "sudodem/SphereShape.hpp"

namespace sudodem {

class Bo1_Sphere_Aabb final : public Bo1For<SphereShape> {
 public:
  static constexpr const char* kTypeName = "Bo1_Sphere_Aabb";
  static constexpr const char* kTypeDoc = "Axis-aligned box of a sphere.";
  static void declare(Declaration<Bo1_Sphere_Aabb>& d) {
    d.real("aabbEnlargeFactor", &Bo1_Sphere_Aabb::aabbEnlargeFactor, -1,
           "scale the box half-size by this factor when positive (-1: exact box)");
  }
  void go(Scene& scene, BodyId id, const SphereShape& sphere) const override {
    auto& b = scene.bodies;
    const auto i = static_cast<std::size_t>(id);
    Real r = sphere.radius;
    if (aabbEnlargeFactor > 0) r *= aabbEnlargeFactor;
    const Vector3r h = Vector3r::Constant(r);
    b.aabbMin[i] = b.pos[i] - h;
    b.aabbMax[i] = b.pos[i] + h;
  }

  Real aabbEnlargeFactor = -1;
};

}  // namespace sudodem

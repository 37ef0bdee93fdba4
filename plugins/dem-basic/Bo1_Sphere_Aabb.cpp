// SPDX-License-Identifier: GPL-3.0-or-later
#include "Bo1_Sphere_Aabb.hpp"

#include "Sphere.hpp"

namespace sudodem {

Bo1_Sphere_Aabb::Bo1_Sphere_Aabb(const Params& p) : BoundFunctor(p), aabbEnlargeFactor(p.real("aabbEnlargeFactor")) {}

Schema Bo1_Sphere_Aabb::schema() {
  Schema s = Component::baseSchema();
  s.real("aabbEnlargeFactor", -1, "scale the box half-size by this factor when positive (-1: exact box)");
  return s;
}

void Bo1_Sphere_Aabb::go(Scene& scene, BodyId id) const {
  auto& b = scene.bodies;
  const auto i = static_cast<std::size_t>(id);
  Real r = static_cast<const Sphere&>(*b.shape[i]).radius;
  if (aabbEnlargeFactor > 0) r *= aabbEnlargeFactor;
  const Vector3r h = Vector3r::Constant(r);
  b.aabbMin[i] = b.pos[i] - h;
  b.aabbMax[i] = b.pos[i] + h;
}

}  // namespace sudodem

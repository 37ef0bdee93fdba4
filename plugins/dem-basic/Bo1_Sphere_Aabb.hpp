// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Functors.hpp"

namespace sudodem {

class Bo1_Sphere_Aabb : public BoundFunctor {
 public:
  explicit Bo1_Sphere_Aabb(const Params& p);
  static Schema schema();
  void go(Scene& scene, BodyId id) const override;

  Real aabbEnlargeFactor;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Functors.hpp"

namespace sudodem {

class Bo1_Wall_Aabb : public BoundFunctor {
 public:
  explicit Bo1_Wall_Aabb(const Params& p) : BoundFunctor(p) {}
  static Schema schema() { return Component::baseSchema(); }
  void go(Scene& scene, BodyId id) const override;
};

}  // namespace sudodem

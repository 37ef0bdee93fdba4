// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Functors.hpp"

namespace sudodem {

/// The exact axis-aligned box of a turned superquadric: half-extent along global axis k is
/// the support function h(R^T e_k) (tight for every orientation and exponent).
class Bo1_Superquadrics_Aabb : public BoundFunctor {
 public:
  explicit Bo1_Superquadrics_Aabb(const Params& p) : BoundFunctor(p) {}
  static Schema schema() { return Component::baseSchema(); }
  void go(Scene& scene, BodyId id) const override;
};

}  // namespace sudodem

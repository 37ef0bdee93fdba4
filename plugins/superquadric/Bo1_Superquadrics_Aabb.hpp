// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "Superquadrics.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

/// The exact axis-aligned box of a turned superquadric: half-extent along global axis k is
/// the support function h(R^T e_k) (tight for every orientation and exponent).
class Bo1_Superquadrics_Aabb final : public Bo1For<Superquadrics> {
 public:
  static constexpr const char* kTypeName = "Bo1_Superquadrics_Aabb";
  static constexpr const char* kTypeDoc = "Exact (support-function) axis-aligned box of a turned superquadric.";
  void go(Scene& scene, BodyId id, const Superquadrics& s) const override;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "PolySuperellipsoid.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

/// The exact axis-aligned box of a turned poly-superellipsoid: along global axis k the box
/// reaches h(R^T e_k) beyond the body's position and h(-R^T e_k) below it (the shape is not
/// centrally symmetric, so both support values are needed).
class Bo1_PolySuperellipsoid_Aabb final : public Bo1For<PolySuperellipsoid> {
 public:
  static constexpr const char* kTypeName = "Bo1_PolySuperellipsoid_Aabb";
  static constexpr const char* kTypeDoc =
      "Exact axis-aligned box of a turned poly-superellipsoid (support points along the six global half-axes).";
  void go(Scene& scene, BodyId id, const PolySuperellipsoid& s) const override;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "GJKParticle.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

/// The exact axis-aligned box of a turned GJK particle: along global axis k the core
/// reaches h(R^T e_k) above and h(-R^T e_k) below the body's position (two support values:
/// a cone is not centrally symmetric), and the margin rounds every side.
class Bo1_GJKParticle_Aabb final : public Bo1For<GJKParticle> {
 public:
  static constexpr const char* kTypeName = "Bo1_GJKParticle_Aabb";
  static constexpr const char* kTypeDoc =
      "Exact (support-function) axis-aligned box of a turned GJK particle, enlarged by its margin.";
  void go(Scene& scene, BodyId id, const GJKParticle& s) const override;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "Superellipse.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

/// The axis-aligned box of a superellipse. Superellipses rotate as non-aspherical bodies
/// (Superellipse::aspherical), whose turns the collider does not track between its runs,
/// so by default the box is the one of every orientation: the square of half-size
/// boundingRadius() in x and y (the true largest radius, tighter than SudoDEM's
/// 1.05 max(rx, ry), times sqrt 2 if eps < 1). With `exact` the box is the one of the
/// current orientation, from the support function along the global axes; it is safe only
/// when the broad phase runs every step (InsertionSortCollider verletDist 0). z: the
/// lamina's zero extent (the collider's margin makes it overlap other bodies at z = 0).
class Bo1_Superellipse_Aabb final : public Bo1For<Superellipse> {
 public:
  static constexpr const char* kTypeName = "Bo1_Superellipse_Aabb";
  static constexpr const char* kTypeDoc =
      "Axis-aligned box of a 2D superellipse: the square of half-size the bounding radius (valid for any "
      "orientation), or with exact the box of the current orientation (support function).";
  static void declare(Declaration<Bo1_Superellipse_Aabb>& d) {
    d.boolean("exact", &Bo1_Superellipse_Aabb::exact, false,
              "the box of the current orientation (needs the broad phase at every step: collider verletDist 0); "
              "false: the box of any orientation");
  }
  void go(Scene& scene, BodyId id, const Superellipse& s) const override;

  bool exact = false;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Declaration.hpp"
#include "sudodem/PlaneShape.hpp"

namespace sudodem {

/// An infinite plane through the body's position, normal to a coordinate axis. Its axis
/// and sense live in the SDK's PlaneShape, so that other plugins can read them.
class Wall final : public PlaneShape {
 public:
  static constexpr const char* kTypeName = "Wall";
  static constexpr const char* kTypeDoc =
      "An infinite plane through the body's position, normal to a coordinate axis; fixed by default.";
  using Super = PlaneShape;
  static void declare(Declaration<Wall>& d) {
    d.integer("axis", &Wall::axis, 0, "axis of the wall's normal: 0 = x, 1 = y, 2 = z").range(0, 2);
    d.integer("sense", &Wall::sense, 0, "side that interacts: +1 the positive side, -1 the negative side, 0 both")
        .range(-1, 1);
  }
};

}  // namespace sudodem

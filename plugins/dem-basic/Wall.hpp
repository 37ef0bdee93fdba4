// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/PlaneShape.hpp"

namespace sudodem {

/// An infinite plane through the body's position, normal to a coordinate axis. Its axis
/// and sense live in the SDK's PlaneShape, so that other plugins can read them.
class Wall : public PlaneShape {
 public:
  explicit Wall(const Params& p);
  static Schema schema();
};

}  // namespace sudodem

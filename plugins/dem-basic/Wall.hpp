// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <limits>

#include "sudodem/Shape.hpp"

namespace sudodem {

/// An infinite plane through the body's position, normal to a coordinate axis.
class Wall : public Shape {
 public:
  explicit Wall(const Params& p);
  static Schema schema();

  int axis;   ///< 0, 1, 2: normal along x, y, z
  int sense;  ///< -1 or +1: only that side interacts; 0: both sides

  Real volume() const override { return 0; }
  MassProperties massProperties(Real) const override { return {}; }
  bool fixedByDefault() const override { return true; }
  Real boundingRadius() const override { return std::numeric_limits<Real>::infinity(); }
};

}  // namespace sudodem

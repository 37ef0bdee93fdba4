// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <limits>

#include "sudodem/Shape.hpp"

namespace sudodem {

/// An infinite plane normal to a coordinate axis, through its body's position. Shapes of
/// this kind (the Wall of dem-basic) expose their geometry here, so that contact functors
/// of other plugins can handle them without including another plugin's headers.
class PlaneShape : public Shape {
 public:
  using Shape::Shape;

  int axis = 0;   ///< 0, 1, 2: normal along x, y, z
  int sense = 0;  ///< -1 or +1: only that side interacts; 0: both sides

  Real volume() const override { return 0; }
  MassProperties massProperties(Real) const override { return {}; }
  bool fixedByDefault() const override { return true; }
  Real boundingRadius() const override { return std::numeric_limits<Real>::infinity(); }
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <limits>

#include "sudodem/IGeom.hpp"
#include "sudodem/Shape.hpp"

namespace sudodem {

/// An infinite plane normal to a coordinate axis, through its body's position. Shapes of
/// this kind (the Wall of dem-basic) expose their geometry here, so that contact functors
/// of other plugins can handle them without including another plugin's headers.
class PlaneShape : public Shape {
 public:
  static constexpr const char* kTypeName = "PlaneShape";

  int axis = 0;   ///< 0, 1, 2: normal along x, y, z
  int sense = 0;  ///< -1 or +1: only that side interacts; 0: both sides

  /// The one rule for which way a wall pushes a body whose centre is `offset` in front of
  /// the plane (along +axis): a one-sided wall always towards its active side; a two-sided
  /// wall towards the side the centre is on when the contact starts (a centre exactly on
  /// the plane: -1), and a running contact (`running`, its geometry) keeps its side, so a
  /// body pushed through a two-sided wall is pushed back rather than across.
  Real side(Real offset, const IGeom* running = nullptr) const {
    if (sense != 0) return static_cast<Real>(sense);
    if (running != nullptr && running->normal[axis] != 0) return running->normal[axis] > 0 ? 1.0 : -1.0;
    return offset > 0 ? 1.0 : -1.0;
  }
  /// The one test for "is a wall".
  static bool is(const Shape& s) { return dynamic_cast<const PlaneShape*>(&s) != nullptr; }

  Real volume() const override { return 0; }
  MassProperties massProperties(Real) const override { return {}; }
  bool fixedByDefault() const override { return true; }
  Real boundingRadius() const override { return std::numeric_limits<Real>::infinity(); }
  /// In a 2D scene a wall is a line of the x-y plane: its normal is x or y, never z.
  bool fitsDimension(int dimension) const override { return dimension == 3 || axis != 2; }
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "Superellipse.hpp"
#include "SuperellipseGeom.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/PlaneShape.hpp"

namespace sudodem {

/// A wall (body 1, any PlaneShape; in a 2D scene a line normal to x or y) against a
/// superellipse (body 2). The normal is sense * e_axis, or for sense 0 towards the side of
/// the particle's centre when the contact starts (PlaneShape::side); the particle's
/// deepest point is its support point in -normal, the depth its distance behind the line.
class Ig2_Wall_Superellipse_SuperellipseGeom final : public Ig2For<PlaneShape, Superellipse, SuperellipseGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_Wall_Superellipse_SuperellipseGeom";
  static constexpr const char* kTypeDoc =
      "Contact of a wall and a 2D superellipse (support point in -normal; sense 0: both sides).";
  bool go(const Scene& scene, const PlaneShape& wall, const Superellipse& s, Contact& c,
          SuperellipseGeom* geom) const override;
};

}  // namespace sudodem

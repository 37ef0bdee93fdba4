// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "Superquadrics.hpp"
#include "SuperquadricsGeom.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/PlaneShape.hpp"

namespace sudodem {

/// A wall (body 1, any PlaneShape) against a superquadric (body 2). The normal is
/// sense * e_axis, or for sense 0 towards the side of the particle's centre; the particle's
/// deepest point is its support point in -normal, depth its distance behind the plane.
class Ig2_Wall_Superquadrics_SuperquadricsGeom final : public Ig2For<PlaneShape, Superquadrics, SuperquadricsGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_Wall_Superquadrics_SuperquadricsGeom";
  static constexpr const char* kTypeDoc =
      "Contact of a wall and a superquadric (support point in -normal; sense 0: both sides).";
  bool go(const Scene& scene, const PlaneShape& wall, const Superquadrics& s, Contact& c,
          SuperquadricsGeom* geom) const override;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "PolySuperellipsoid.hpp"
#include "PolySuperellipsoidGeom.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/PlaneShape.hpp"

namespace sudodem {

/// A wall (body 1, any PlaneShape) against a poly-superellipsoid (body 2). The normal is
/// sense * e_axis, or for sense 0 towards the side of the particle's mass centre when the
/// contact starts (PlaneShape::side); the particle's deepest point is its support point in
/// -normal, the depth its distance behind the plane.
class Ig2_Wall_PolySuperellipsoid_PolySuperellipsoidGeom final
    : public Ig2For<PlaneShape, PolySuperellipsoid, PolySuperellipsoidGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_Wall_PolySuperellipsoid_PolySuperellipsoidGeom";
  static constexpr const char* kTypeDoc =
      "Contact of a wall and a poly-superellipsoid (support point in -normal; sense 0: both sides).";
  bool go(const Scene& scene, const PlaneShape& wall, const PolySuperellipsoid& s, Contact& c,
          PolySuperellipsoidGeom* geom) const override;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "HertzGeom.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/PlaneShape.hpp"
#include "sudodem/SphereShape.hpp"

namespace hertzmindlin {

/// Contact geometry of a wall (body 1) and a sphere (body 2) for the Hertz-Mindlin law,
/// through the SDK's PlaneShape and SphereShape (dem-basic's Wall and Sphere derive from
/// them). The wall pushes the sphere towards the side PlaneShape::side names.
class Ig2_Wall_Sphere_HertzGeom final : public Ig2For<PlaneShape, SphereShape, HertzGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_Wall_Sphere_HertzGeom";
  static constexpr const char* kTypeDoc =
      "Hertzian contact geometry of a wall and a sphere; R* = R (sense 0: both sides).";

  bool go(const Scene& scene, const PlaneShape& wall, const SphereShape& sphere, Contact& c,
          HertzGeom* geom) const override {
    const auto& pos = scene.bodies.pos;
    const auto iw = static_cast<std::size_t>(c.id1), is = static_cast<std::size_t>(c.id2);
    const Real r = sphere.radius;
    const int ax = wall.axis;
    const Real offset = pos[is][ax] - pos[iw][ax];
    const Real side = wall.side(offset, geom);
    const Real dist = side * offset;  // of the centre in front of the active side
    const bool isNew = geom == nullptr;
    // A contact starts only in front of the active side; it ends when the overlap does.
    if (dist >= r || (isNew && dist <= 0)) return false;
    HertzGeom& g = isNew ? create(c) : *geom;
    Vector3r n = Vector3r::Zero();
    n[ax] = side;
    g.penetrationDepth = r - dist;
    g.contactPoint = pos[is];
    g.contactPoint[ax] = pos[iw][ax];
    g.radius1 = g.radius2 = g.effectiveRadius = r;
    g.precompute(scene, c.id1, c.id2, n, isNew);
    return true;
  }
};

}  // namespace hertzmindlin

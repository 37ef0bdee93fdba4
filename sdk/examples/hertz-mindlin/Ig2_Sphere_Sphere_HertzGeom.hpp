// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cmath>

#include "HertzGeom.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/SphereShape.hpp"

namespace hertzmindlin {

/// Contact geometry of two spheres for the Hertz-Mindlin law. It dispatches on the SDK's
/// SphereShape, which the Sphere of another plugin (dem-basic) derives from.
class Ig2_Sphere_Sphere_HertzGeom final : public Ig2For<SphereShape, SphereShape, HertzGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_Sphere_Sphere_HertzGeom";
  static constexpr const char* kTypeDoc =
      "Hertzian contact geometry of two spheres; R* = R1 R2/(R1 + R2), the contact lasts while they overlap.";

  bool go(const Scene& scene, const SphereShape& s1, const SphereShape& s2, Contact& c,
          HertzGeom* geom) const override {
    const auto& pos = scene.bodies.pos;
    const Real r1 = s1.radius, r2 = s2.radius;
    const Vector3r d = pos[static_cast<std::size_t>(c.id2)] - pos[static_cast<std::size_t>(c.id1)];
    const Real dist = d.norm();
    // Hertz has no force at a distance: the contact exists while the spheres overlap.
    if (dist >= r1 + r2 || dist <= 0) return false;
    const bool isNew = geom == nullptr;
    HertzGeom& g = isNew ? create(c) : *geom;
    const Vector3r n = d / dist;
    g.penetrationDepth = r1 + r2 - dist;
    // The middle of the overlap, on the line of centres.
    g.contactPoint = pos[static_cast<std::size_t>(c.id1)] + (r1 - 0.5 * g.penetrationDepth) * n;
    g.radius1 = r1;
    g.radius2 = r2;
    g.effectiveRadius = r1 * r2 / (r1 + r2);
    g.precompute(scene, c.id1, c.id2, n, isNew);
    return true;
  }
};

}  // namespace hertzmindlin

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "GJKParticle.hpp"
#include "GJKParticleGeom.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/PlaneShape.hpp"

namespace sudodem {

/// A wall (body 1, any PlaneShape) against a rounded GJK particle (body 2). The normal is
/// sense * e_axis, or for sense 0 towards the side of the particle's centre (kept while the
/// contact runs); the particle's deepest point is its core's support point in -normal moved
/// by the margin along -normal, the depth its distance behind the plane.
class Ig2_Wall_GJKParticle_GJKParticleGeom final : public Ig2For<PlaneShape, GJKParticle, GJKParticleGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_Wall_GJKParticle_GJKParticleGeom";
  static constexpr const char* kTypeDoc =
      "Contact of a wall and a GJK particle (core support point in -normal, minus the margin; sense 0: both sides).";
  bool go(const Scene& scene, const PlaneShape& wall, const GJKParticle& s, Contact& c,
          GJKParticleGeom* geom) const override;
};

}  // namespace sudodem

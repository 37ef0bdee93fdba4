// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "GJKParticle.hpp"
#include "GJKParticleGeom.hpp"
#include "PointCore.hpp"
#include "sudodem/ConvexContact.hpp"
#include "sudodem/ConvexShape.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

/// A GJK particle (body 1) against any other convex shape (body 2) of any plugin, read
/// through the SDK's ConvexShape: a superellipsoid, a sphere (an SDK SphereShape: a point
/// core rounded by its radius, so the answer is exact) or any other support mapping (no
/// margin). The same GJK/EPA search as Ig2_GJKParticle_GJKParticle_GJKParticleGeom, which
/// the dispatcher prefers for two GJK particles (nearer in their lineage).
class Ig2_GJKParticle_ConvexShape_GJKParticleGeom final : public Ig2For<GJKParticle, ConvexShape, GJKParticleGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_GJKParticle_ConvexShape_GJKParticleGeom";
  static constexpr const char* kTypeDoc =
      "Contact of a GJK particle and any convex shape (superellipsoid, sphere, ...) by the GJK/EPA routine on their "
      "support mappings.";
  static void declare(Declaration<Ig2_GJKParticle_ConvexShape_GJKParticleGeom>& d);
  bool go(const Scene& scene, const GJKParticle& s1, const ConvexShape& s2, Contact& c,
          GJKParticleGeom* geom) const override;

  /// Diagnostics of the routine (shared by the parallel loop; relaxed atomics).
  mutable convex::Counters counters;

 private:
  PointCore point_;  ///< the core of a sphere
};

}  // namespace sudodem

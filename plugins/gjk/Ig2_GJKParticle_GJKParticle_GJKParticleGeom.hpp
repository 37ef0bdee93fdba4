// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "GJKParticle.hpp"
#include "GJKParticleGeom.hpp"
#include "sudodem/ConvexContact.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

/// Two GJK particles: the SDK's GJK/EPA routine (sudodem/ConvexContact.hpp) on the cores
/// with both margins, warm-started from the last step; two GJKSpheres by the closed form
/// (radius + margin each). The contact is kept however deep the cores overlap (EPA).
class Ig2_GJKParticle_GJKParticle_GJKParticleGeom final : public Ig2For<GJKParticle, GJKParticle, GJKParticleGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_GJKParticle_GJKParticle_GJKParticleGeom";
  static constexpr const char* kTypeDoc =
      "Contact of two GJK particles (GJK distance of the cores, EPA when they overlap, both margins; warm-started).";
  static void declare(Declaration<Ig2_GJKParticle_GJKParticle_GJKParticleGeom>& d);
  bool go(const Scene& scene, const GJKParticle& s1, const GJKParticle& s2, Contact& c,
          GJKParticleGeom* geom) const override;

  /// Diagnostics of the routine (shared by the parallel loop; relaxed atomics).
  mutable convex::Counters counters;
};

}  // namespace sudodem

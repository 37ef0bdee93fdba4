// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "GJKParticleGeom.hpp"
#include "GJKParticlePhys.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

/// SudoDEM's GJKParticleLaw: the linear spring-dashpot-Coulomb law every non-spherical
/// family shares, the SDK's linearSpringDashpotCoulomb (docs/design.md, "The linear law"),
/// with the damping ratios of the physics. Ends the contact when the rounded bodies
/// separate (SudoDEM ends it when the bounding boxes do; the geometry functors return
/// false then, as for superquadrics).
class GJKParticleLaw final : public LawFor<GJKParticleGeom, GJKParticlePhys> {
 public:
  static constexpr const char* kTypeName = "GJKParticleLaw";
  static constexpr const char* kTypeDoc = "Linear spring-dashpot-Coulomb law of SudoDEM for GJK particles.";
  static void declare(Declaration<GJKParticleLaw>& d);
  bool go(const Scene& scene, GJKParticleGeom& g, GJKParticlePhys& p, Contact& c) const override;
};

}  // namespace sudodem

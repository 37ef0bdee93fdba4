// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "GJKParticlePhys.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/ScGeom.hpp"

namespace sudodem {

/// SudoDEM's GJKParticleLaw: the linear spring-dashpot-Coulomb law every non-spherical
/// family shares, the SDK's linearSpringDashpotCoulomb (docs/design.md, "The linear law"),
/// with the damping ratios of the physics. Ends the contact when the rounded bodies
/// separate (SudoDEM ends it when the bounding boxes do; the geometry functors return
/// false then, as for superquadrics).
/// Takes any geometry of the SDK's contact frame (ScGeom and what derives from it), not only
/// GJKParticleGeom: a body with GJKParticleMat may meet a superellipsoid or a sphere whose
/// own functors make the geometry (a wall with GJKParticleMat against a superellipsoid),
/// and the contact must still get this law rather than a law of another material family.
class GJKParticleLaw final : public LawFor<ScGeom, GJKParticlePhys> {
 public:
  static constexpr const char* kTypeName = "GJKParticleLaw";
  static constexpr const char* kTypeDoc =
      "Linear spring-dashpot-Coulomb law of SudoDEM for GJK particles (GJKParticlePhys), on any contact-frame geometry "
      "(ScGeom and derived).";
  static void declare(Declaration<GJKParticleLaw>& d);
  bool go(const Scene& scene, ScGeom& g, GJKParticlePhys& p, Contact& c) const override;
};

}  // namespace sudodem

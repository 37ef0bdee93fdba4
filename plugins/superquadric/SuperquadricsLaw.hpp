// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "SuperquadricsGeom.hpp"
#include "SuperquadricsPhys.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

/// SudoDEM's linear law for non-spherical particles, the SDK's linearSpringDashpotCoulomb
/// (docs/design.md, "The linear law"): normal spring kn * depth, viscous normal damping
/// that never makes the force attractive, incremental shear spring turned with the contact
/// frame, Coulomb cap (viscous shear force only while sticking), force and torques applied
/// at the contact point. Ends the contact when the bodies separate.
class SuperquadricsLaw final : public LawFor<SuperquadricsGeom, SuperquadricsPhys> {
 public:
  static constexpr const char* kTypeName = "SuperquadricsLaw";
  static constexpr const char* kTypeDoc = "Linear spring-dashpot-Coulomb law of SudoDEM for non-spherical particles.";
  static void declare(Declaration<SuperquadricsLaw>& d);
  bool go(const Scene& scene, SuperquadricsGeom& g, SuperquadricsPhys& p, Contact& c) const override;
};

}  // namespace sudodem

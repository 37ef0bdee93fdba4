// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "PolySuperellipsoidPhys.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/ScGeom.hpp"

namespace sudodem {

/// SudoDEM's PolySuperellipsoidLaw: the linear spring-dashpot-Coulomb law every
/// non-spherical family shares, the SDK's linearSpringDashpotCoulomb (docs/design.md, "The
/// linear law"), with the damping ratios of the physics. Ends the contact when the bodies
/// separate. Takes any geometry of the SDK's contact frame (ScGeom and what derives from
/// it), so that it serves PolySuperellipsoidGeom from any functor that makes one.
class PolySuperellipsoidLaw final : public LawFor<ScGeom, PolySuperellipsoidPhys> {
 public:
  static constexpr const char* kTypeName = "PolySuperellipsoidLaw";
  static constexpr const char* kTypeDoc =
      "Linear spring-dashpot-Coulomb law of SudoDEM for poly-superellipsoids (PolySuperellipsoidPhys), on any "
      "contact-frame geometry (ScGeom and derived).";
  static void declare(Declaration<PolySuperellipsoidLaw>& d);
  bool go(const Scene& scene, ScGeom& g, PolySuperellipsoidPhys& p, Contact& c) const override;
};

}  // namespace sudodem

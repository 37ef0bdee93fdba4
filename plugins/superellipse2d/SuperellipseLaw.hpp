// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "SuperellipsePhys.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/ScGeom.hpp"

namespace sudodem {

/// SudoDEM's SuperellipseLaw: the linear spring-dashpot-Coulomb law every non-spherical
/// family shares, the SDK's linearSpringDashpotCoulomb (docs/design.md, "The linear law"),
/// with the damping ratios of the physics. Takes any ScGeom, so that disk contacts (the
/// ScGeom of dem-basic's sphere functors) with SuperellipseMat work too. In a 2D scene the
/// normal and the contact point lie in the x-y plane, so the forces do and the torques are
/// about z.
class SuperellipseLaw final : public LawFor<ScGeom, SuperellipsePhys> {
 public:
  static constexpr const char* kTypeName = "SuperellipseLaw";
  static constexpr const char* kTypeDoc =
      "Linear spring-dashpot-Coulomb law of SudoDEM for 2D superellipses and disks (SuperellipsePhys), on any "
      "contact-frame geometry (ScGeom and derived).";
  static void declare(Declaration<SuperellipseLaw>& d);
  bool go(const Scene& scene, ScGeom& g, SuperellipsePhys& p, Contact& c) const override;
};

}  // namespace sudodem

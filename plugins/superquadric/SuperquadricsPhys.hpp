// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <limits>

#include "sudodem/IPhys.hpp"

namespace sudodem {

/// Linear spring-dashpot-Coulomb contact physics (SudoDEM's SuperquadricsPhys).
class SuperquadricsPhys : public IPhys {
 public:
  Real tangensOfFrictionAngle = std::numeric_limits<Real>::quiet_NaN();
  Real betan = 0;  ///< normal viscous damping, fraction of critical
  Real betas = 0;  ///< tangential viscous damping, fraction of critical
  /// Contacts with a sphere's ScGeom only: last step's normal, to turn the shear force
  /// with the contact frame (a SuperquadricsGeom keeps its own).
  Vector3r previousNormal = Vector3r::Zero();
};

}  // namespace sudodem

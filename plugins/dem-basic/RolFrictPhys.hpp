// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "FrictPhys.hpp"

namespace sudodem {

/// Physics of RollingResistanceLaw: rolling and twisting springs with their moments.
class RolFrictPhys : public FrictPhys {
 public:
  Real kr = 0, ktw = 0;
  Real maxRollPl = -1, maxTwistPl = -1;
  Vector3r momentBending = Vector3r::Zero();
  Vector3r momentTwist = Vector3r::Zero();
};

}  // namespace sudodem

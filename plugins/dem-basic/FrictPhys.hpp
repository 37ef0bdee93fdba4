// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <limits>

#include "sudodem/IPhys.hpp"

namespace sudodem {

class FrictPhys : public IPhys {
 public:
  Real tangensOfFrictionAngle = std::numeric_limits<Real>::quiet_NaN();
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/LinearContactPhys.hpp"

namespace sudodem {

/// SudoDEM's PolySuperellipsoidPhys: the SDK's LinearContactPhys (stiffnesses, friction,
/// viscous damping ratios), under its own name so that PolySuperellipsoidLaw is the law of
/// the contacts Ip2_PolySuperellipsoidMat_PolySuperellipsoidMat_PolySuperellipsoidPhys makes.
class PolySuperellipsoidPhys : public LinearContactPhys {
 public:
  static constexpr const char* kTypeName = "PolySuperellipsoidPhys";
  using Super = LinearContactPhys;
};

}  // namespace sudodem

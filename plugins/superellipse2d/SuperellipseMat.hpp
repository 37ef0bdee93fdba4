// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/LinearContactMat.hpp"

namespace sudodem {

/// SudoDEM's SuperellipseMat: field for field the SDK's LinearContactMat (explicit contact
/// stiffnesses, friction, viscous damping ratios), as PolySuperellipsoidMat is.
class SuperellipseMat final : public LinearContactMat {
 public:
  static constexpr const char* kTypeName = "SuperellipseMat";
  static constexpr const char* kTypeDoc =
      "SudoDEM's material for 2D superellipses and disks: Kn, Ks, friction angle, viscous damping ratios betan, "
      "betas.";
  using Super = LinearContactMat;
  static void declare(Declaration<SuperellipseMat>& d) { declareLinear(d); }
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/LinearContactMat.hpp"

namespace sudodem {

/// SudoDEM's PolySuperellipsoidMat: field for field the SDK's LinearContactMat (explicit
/// contact stiffnesses, friction, viscous damping ratios), as SuperquadricsMat and
/// GJKParticleMat are.
class PolySuperellipsoidMat final : public LinearContactMat {
 public:
  static constexpr const char* kTypeName = "PolySuperellipsoidMat";
  static constexpr const char* kTypeDoc =
      "SudoDEM's material for poly-superellipsoids: Kn, Ks, friction angle, viscous damping ratios betan, betas "
      "(the fields of SuperquadricsMat).";
  using Super = LinearContactMat;
  static void declare(Declaration<PolySuperellipsoidMat>& d) { declareLinear(d); }
};

}  // namespace sudodem

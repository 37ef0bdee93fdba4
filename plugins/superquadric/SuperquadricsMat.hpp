// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/LinearContactMat.hpp"

namespace sudodem {

/// SudoDEM's material of non-spherical particles: explicit contact stiffnesses, friction
/// and viscous damping ratios (the SDK's LinearContactMat, which the gjk plugin's
/// GJKParticleMat shares).
class SuperquadricsMat final : public LinearContactMat {
 public:
  static constexpr const char* kTypeName = "SuperquadricsMat";
  static constexpr const char* kTypeDoc =
      "SudoDEM's material for non-spherical particles: Kn, Ks, friction angle, viscous damping ratios betan, betas.";
  using Super = LinearContactMat;
  static void declare(Declaration<SuperquadricsMat>& d) { declareLinear(d); }
};

}  // namespace sudodem

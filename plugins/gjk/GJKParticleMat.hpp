// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/LinearContactMat.hpp"

namespace sudodem {

/// SudoDEM's GJKParticleMat: field for field SuperquadricsMat (the SDK's LinearContactMat),
/// so that Ip2_GJKParticleMat_GJKParticleMat_GJKParticlePhys, typed on LinearContactMat,
/// also combines it with a superellipsoid's SuperquadricsMat in mixed scenes.
class GJKParticleMat final : public LinearContactMat {
 public:
  static constexpr const char* kTypeName = "GJKParticleMat";
  static constexpr const char* kTypeDoc =
      "SudoDEM's material for GJK particles: Kn, Ks, friction angle, viscous damping ratios betan, betas "
      "(the fields of SuperquadricsMat).";
  using Super = LinearContactMat;
  static void declare(Declaration<GJKParticleMat>& d) { declareLinear(d); }
};

}  // namespace sudodem

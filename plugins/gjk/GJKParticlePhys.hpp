// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/LinearContactPhys.hpp"

namespace sudodem {

/// SudoDEM's GJKParticlePhys: the SDK's LinearContactPhys (stiffnesses, friction, viscous
/// damping ratios), under its own name so that GJKParticleLaw is the law of the contacts
/// Ip2_GJKParticleMat_GJKParticleMat_GJKParticlePhys makes.
class GJKParticlePhys : public LinearContactPhys {
 public:
  static constexpr const char* kTypeName = "GJKParticlePhys";
  using Super = LinearContactPhys;
};

}  // namespace sudodem

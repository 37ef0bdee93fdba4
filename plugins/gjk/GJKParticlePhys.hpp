// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/LinearContactPhys.hpp"

namespace sudodem {

/// SudoDEM's GJKParticlePhys: the SDK's LinearContactPhys (stiffnesses, friction, viscous
/// damping ratios), under its own name so that GJKParticleLaw is the law of the contacts
/// Ip2_GJKParticleMat_GJKParticleMat_GJKParticlePhys makes; with the torque of the
/// contact's twisting spring (GJKParticleLaw), contact history like the shear force.
class GJKParticlePhys : public LinearContactPhys {
 public:
  static constexpr const char* kTypeName = "GJKParticlePhys";
  using Super = LinearContactPhys;

  Real twistTorque = 0;  ///< about the normal, on body 2 (N m)

  void saveState(nlohmann::json& out) const override {
    LinearContactPhys::saveState(out);
    state::put(out, "twistTorque", twistTorque);
  }
  void loadState(const nlohmann::json& in) override {
    LinearContactPhys::loadState(in);
    state::get(in, "twistTorque", twistTorque);
  }
};

}  // namespace sudodem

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

  void saveState(nlohmann::json& out) const override {
    IPhys::saveState(out);
    state::put(out, "tangensOfFrictionAngle", tangensOfFrictionAngle);
    state::put(out, "betan", betan);
    state::put(out, "betas", betas);
  }
  void loadState(const nlohmann::json& in) override {
    IPhys::loadState(in);
    state::get(in, "tangensOfFrictionAngle", tangensOfFrictionAngle);
    state::get(in, "betan", betan);
    state::get(in, "betas", betas);
  }
  bool frictionTangent(Real& out) const override {
    out = tangensOfFrictionAngle;
    return true;
  }
  bool adoptFriction(const IPhys& fresh) override {
    const auto* f = dynamic_cast<const SuperquadricsPhys*>(&fresh);
    if (f == nullptr) return false;
    tangensOfFrictionAngle = f->tangensOfFrictionAngle;
    return true;
  }
};

}  // namespace sudodem

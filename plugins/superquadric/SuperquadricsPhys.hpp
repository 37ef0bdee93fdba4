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
  /// Contacts with a sphere's ScGeom only: last step's normal, to turn the shear force
  /// with the contact frame (a SuperquadricsGeom keeps its own).
  Vector3r previousNormal = Vector3r::Zero();

  void saveState(nlohmann::json& out) const override {
    IPhys::saveState(out);
    state::put(out, "tangensOfFrictionAngle", tangensOfFrictionAngle);
    state::put(out, "betan", betan);
    state::put(out, "betas", betas);
    state::put(out, "previousNormal", previousNormal);
  }
  void loadState(const nlohmann::json& in) override {
    IPhys::loadState(in);
    state::get(in, "tangensOfFrictionAngle", tangensOfFrictionAngle);
    state::get(in, "betan", betan);
    state::get(in, "betas", betas);
    state::get(in, "previousNormal", previousNormal);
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

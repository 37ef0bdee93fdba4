// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/FrictPhys.hpp"

namespace sudodem {

/// Linear spring-dashpot-Coulomb contact physics (SudoDEM's SuperquadricsPhys): the SDK's
/// FrictPhys (stiffnesses, friction) with the viscous damping ratios.
class SuperquadricsPhys : public FrictPhys {
 public:
  static constexpr const char* kTypeName = "SuperquadricsPhys";
  using Super = FrictPhys;

  Real betan = 0;  ///< normal viscous damping, fraction of critical
  Real betas = 0;  ///< tangential viscous damping, fraction of critical
  /// Contacts with a sphere's ScGeom only: last step's normal, to turn the shear force
  /// with the contact frame (a SuperquadricsGeom keeps its own).
  Vector3r previousNormal = Vector3r::Zero();

  void saveState(nlohmann::json& out) const override {
    FrictPhys::saveState(out);
    state::put(out, "betan", betan);
    state::put(out, "betas", betas);
    state::put(out, "previousNormal", previousNormal);
  }
  void loadState(const nlohmann::json& in) override {
    FrictPhys::loadState(in);
    state::get(in, "betan", betan);
    state::get(in, "betas", betas);
    state::get(in, "previousNormal", previousNormal);
  }
};

}  // namespace sudodem

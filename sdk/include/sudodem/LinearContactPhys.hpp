// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/FrictPhys.hpp"

namespace sudodem {

/// Physics of SudoDEM's linear spring-dashpot-Coulomb law (linearSpringDashpotCoulomb in
/// sudodem/LinearLaw.hpp): the stiffnesses and friction of FrictPhys with the viscous
/// damping ratios, as made from two LinearContactMat by linearContactRule
/// (sudodem/LinearContactRule.hpp). The families' physics types derive from it.
class LinearContactPhys : public FrictPhys {
 public:
  static constexpr const char* kTypeName = "LinearContactPhys";
  using Super = FrictPhys;

  Real betan = 0;  ///< normal viscous damping, fraction of critical
  Real betas = 0;  ///< tangential viscous damping, fraction of critical

  void saveState(nlohmann::json& out) const override {
    FrictPhys::saveState(out);
    state::put(out, "betan", betan);
    state::put(out, "betas", betas);
  }
  void loadState(const nlohmann::json& in) override {
    FrictPhys::loadState(in);
    state::get(in, "betan", betan);
    state::get(in, "betas", betas);
  }
};

}  // namespace sudodem

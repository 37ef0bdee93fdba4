// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/LinearContactPhys.hpp"

namespace sudodem {

/// Linear spring-dashpot-Coulomb contact physics (SudoDEM's SuperquadricsPhys): the SDK's
/// LinearContactPhys (stiffnesses, friction, viscous damping ratios).
class SuperquadricsPhys : public LinearContactPhys {
 public:
  static constexpr const char* kTypeName = "SuperquadricsPhys";
  using Super = LinearContactPhys;

  /// Contacts with a sphere's ScGeom only: last step's normal, to turn the shear force
  /// with the contact frame (a SuperquadricsGeom keeps its own).
  Vector3r previousNormal = Vector3r::Zero();

  void saveState(nlohmann::json& out) const override {
    LinearContactPhys::saveState(out);
    state::put(out, "previousNormal", previousNormal);
  }
  void loadState(const nlohmann::json& in) override {
    LinearContactPhys::loadState(in);
    state::get(in, "previousNormal", previousNormal);
  }
};

}  // namespace sudodem

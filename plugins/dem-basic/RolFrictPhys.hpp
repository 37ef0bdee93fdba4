// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/FrictPhys.hpp"

namespace sudodem {

/// Physics of RollingResistanceLaw: rolling and twisting springs with their moments.
class RolFrictPhys : public FrictPhys {
 public:
  static constexpr const char* kTypeName = "RolFrictPhys";
  using Super = FrictPhys;

  Real kr = 0, ktw = 0;
  Real maxRollPl = -1, maxTwistPl = -1;
  Vector3r momentBending = Vector3r::Zero();
  Vector3r momentTwist = Vector3r::Zero();

  void saveState(nlohmann::json& out) const override {
    FrictPhys::saveState(out);
    state::put(out, "kr", kr);
    state::put(out, "ktw", ktw);
    state::put(out, "maxRollPl", maxRollPl);
    state::put(out, "maxTwistPl", maxTwistPl);
    state::put(out, "momentBending", momentBending);
    state::put(out, "momentTwist", momentTwist);
  }
  void loadState(const nlohmann::json& in) override {
    FrictPhys::loadState(in);
    state::get(in, "kr", kr);
    state::get(in, "ktw", ktw);
    state::get(in, "maxRollPl", maxRollPl);
    state::get(in, "maxTwistPl", maxTwistPl);
    state::get(in, "momentBending", momentBending);
    state::get(in, "momentTwist", momentTwist);
  }
  /// The twisting limit scales with the friction coefficient too.
  bool adoptFriction(const IPhys& fresh) override {
    const auto* f = dynamic_cast<const RolFrictPhys*>(&fresh);
    if (f == nullptr) return FrictPhys::adoptFriction(fresh);
    tangensOfFrictionAngle = f->tangensOfFrictionAngle;
    maxTwistPl = f->maxTwistPl;
    return true;
  }
};

}  // namespace sudodem

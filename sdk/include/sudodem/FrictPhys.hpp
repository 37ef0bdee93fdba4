// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <limits>

#include "sudodem/IPhys.hpp"

namespace sudodem {

/// Elastic-frictional contact physics: normal and shear stiffness (in IPhys) and the
/// tangent of the friction angle. The physics of every linear law here derives from it.
class FrictPhys : public IPhys {
 public:
  static constexpr const char* kTypeName = "FrictPhys";

  Real tangensOfFrictionAngle = std::numeric_limits<Real>::quiet_NaN();

  void saveState(nlohmann::json& out) const override {
    IPhys::saveState(out);
    state::put(out, "tangensOfFrictionAngle", tangensOfFrictionAngle);
  }
  void loadState(const nlohmann::json& in) override {
    IPhys::loadState(in);
    state::get(in, "tangensOfFrictionAngle", tangensOfFrictionAngle);
  }
  bool frictionTangent(Real& out) const override {
    out = tangensOfFrictionAngle;
    return true;
  }
  bool adoptFriction(const IPhys& fresh) override {
    const auto* f = dynamic_cast<const FrictPhys*>(&fresh);
    if (f == nullptr) return false;
    tangensOfFrictionAngle = f->tangensOfFrictionAngle;
    return true;
  }
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/IPhys.hpp"

namespace hertzmindlin {

/// Physics of a Hertz-Mindlin contact: the effective constants of the pair, fixed when the
/// contact is made, and (in the IPhys fields) the current tangent stiffnesses and forces.
/// The shear force it keeps is the contact's history.
class HertzMindlinPhys : public sudodem::IPhys {
 public:
  sudodem::Real effectiveYoung = 0;          ///< E*: 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 [Pa]
  sudodem::Real effectiveShear = 0;          ///< G*: 1/G* = 2 (2 - nu1)(1 + nu1)/E1 + 2 (2 - nu2)(1 + nu2)/E2 [Pa]
  sudodem::Real effectiveRadius = 0;         ///< R* [m]
  sudodem::Real effectiveMass = 0;           ///< m* = m1 m2 / (m1 + m2), the free body's mass against a fixed one [kg]
  sudodem::Real tangensOfFrictionAngle = 0;  ///< tan of the smaller friction angle of the two materials
  sudodem::Real dampingRatio = 0;            ///< beta from the coefficient of restitution; 0: elastic

  /// Normal elastic force magnitude (4/3) E* sqrt(R*) depth^(3/2) [N].
  sudodem::Real normalElasticForce(sudodem::Real depth) const;
  /// Sets kn = 2 E* sqrt(R* depth) (dFn/ddepth) and ks = 8 G* sqrt(R* depth) for this overlap.
  void updateStiffness(sudodem::Real depth);

  void saveState(nlohmann::json& out) const override {
    IPhys::saveState(out);
    sudodem::state::put(out, "effectiveYoung", effectiveYoung);
    sudodem::state::put(out, "effectiveShear", effectiveShear);
    sudodem::state::put(out, "effectiveRadius", effectiveRadius);
    sudodem::state::put(out, "effectiveMass", effectiveMass);
    sudodem::state::put(out, "tangensOfFrictionAngle", tangensOfFrictionAngle);
    sudodem::state::put(out, "dampingRatio", dampingRatio);
  }
  void loadState(const nlohmann::json& in) override {
    IPhys::loadState(in);
    sudodem::state::get(in, "effectiveYoung", effectiveYoung);
    sudodem::state::get(in, "effectiveShear", effectiveShear);
    sudodem::state::get(in, "effectiveRadius", effectiveRadius);
    sudodem::state::get(in, "effectiveMass", effectiveMass);
    sudodem::state::get(in, "tangensOfFrictionAngle", tangensOfFrictionAngle);
    sudodem::state::get(in, "dampingRatio", dampingRatio);
  }
  bool frictionTangent(sudodem::Real& out) const override {
    out = tangensOfFrictionAngle;
    return true;
  }
  bool adoptFriction(const IPhys& fresh) override {
    const auto* f = dynamic_cast<const HertzMindlinPhys*>(&fresh);
    if (f == nullptr) return false;
    tangensOfFrictionAngle = f->tangensOfFrictionAngle;
    return true;
  }
};

}  // namespace hertzmindlin

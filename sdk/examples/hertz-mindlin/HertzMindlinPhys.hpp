// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cmath>

#include "sudodem/FrictPhys.hpp"

namespace hertzmindlin {

using namespace sudodem;

/// Physics of a Hertz-Mindlin contact: the effective constants of the pair, fixed when the
/// contact is made, the friction tangent (FrictPhys) and, in the IPhys fields, the current
/// tangent stiffnesses and forces. The shear force it keeps is the contact's history.
class HertzMindlinPhys final : public FrictPhys {
 public:
  // No `using Super = FrictPhys;` on purpose: it does not stand in for FrictPhys in
  // dispatch, because its stiffness is set by its own law each step; a linear law for
  // FrictPhys would see kn = 0, so a scene without that law must be refused, not run.
  static constexpr const char* kTypeName = "HertzMindlinPhys";

  Real effectiveYoung = 0;   ///< E*: 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 [Pa]
  Real effectiveShear = 0;   ///< G*: 1/G* = 2 (2 - nu1)(1 + nu1)/E1 + 2 (2 - nu2)(1 + nu2)/E2 [Pa]
  Real effectiveRadius = 0;  ///< R* [m]
  Real effectiveMass = 0;    ///< m* = m1 m2 / (m1 + m2), the free body's mass against a fixed one [kg]
  Real dampingRatio = 0;     ///< beta from the coefficient of restitution; 0: elastic

  /// Normal elastic force magnitude (4/3) E* sqrt(R*) depth^(3/2) [N].
  Real normalElasticForce(Real depth) const {
    return 4.0 / 3.0 * effectiveYoung * std::sqrt(effectiveRadius) * depth * std::sqrt(depth);
  }
  /// Sets kn = 2 E* sqrt(R* depth) (dFn/ddepth) and ks = 8 G* sqrt(R* depth) for this overlap.
  void updateStiffness(Real depth) {
    const Real a = std::sqrt(effectiveRadius * depth);  // contact radius
    kn = 2 * effectiveYoung * a;
    ks = 8 * effectiveShear * a;
  }

  void saveState(nlohmann::json& out) const override {
    FrictPhys::saveState(out);
    state::put(out, "effectiveYoung", effectiveYoung);
    state::put(out, "effectiveShear", effectiveShear);
    state::put(out, "effectiveRadius", effectiveRadius);
    state::put(out, "effectiveMass", effectiveMass);
    state::put(out, "dampingRatio", dampingRatio);
  }
  void loadState(const nlohmann::json& in) override {
    FrictPhys::loadState(in);
    state::get(in, "effectiveYoung", effectiveYoung);
    state::get(in, "effectiveShear", effectiveShear);
    state::get(in, "effectiveRadius", effectiveRadius);
    state::get(in, "effectiveMass", effectiveMass);
    state::get(in, "dampingRatio", dampingRatio);
  }
};

}  // namespace hertzmindlin

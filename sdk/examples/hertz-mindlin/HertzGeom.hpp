// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/ScGeom.hpp"

namespace hertzmindlin {

using namespace sudodem;

/// The SDK's incremental contact frame (normal from body 1 to body 2, contact point,
/// overlap, relative velocity, shear increment, rotate()) plus the effective radius
/// R* = R1 R2 / (R1 + R2) of a Hertzian contact (R for a sphere on a plane).
class HertzGeom final : public ScGeom {
 public:
  static constexpr const char* kTypeName = "HertzGeom";
  using Super = ScGeom;

  Real effectiveRadius = 0;  ///< R* [m]

  void saveState(nlohmann::json& out) const override {
    ScGeom::saveState(out);
    state::put(out, "effectiveRadius", effectiveRadius);
  }
  void loadState(const nlohmann::json& in) override {
    ScGeom::loadState(in);
    state::get(in, "effectiveRadius", effectiveRadius);
  }
};

}  // namespace hertzmindlin

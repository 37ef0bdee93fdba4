// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "RolFrictPhys.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/ScGeom.hpp"

namespace sudodem {

/// SudoDEM's law for spheres: Cundall-Strack forces plus rolling and twisting springs.
class RollingResistanceLaw final : public LawFor<ScGeom, RolFrictPhys> {
 public:
  static constexpr const char* kTypeName = "RollingResistanceLaw";
  static constexpr const char* kTypeDoc = "Cundall-Strack forces plus rolling and twisting resistance (SudoDEM).";
  static void declare(Declaration<RollingResistanceLaw>& d) {
    d.boolean("use_rolling_resistance", &RollingResistanceLaw::useRollingResistance, true,
              "apply the rolling and twisting resisting moments");
  }
  bool go(const Scene& scene, ScGeom& g, RolFrictPhys& p, Contact& c) const override;

  bool useRollingResistance = true;
};

}  // namespace sudodem

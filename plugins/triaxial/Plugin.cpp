// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"

#include "CompressionEngine.hpp"
#include "Micromechanics.hpp"

namespace {

void registerTypes(sudodem::Registrar& reg) {
  using sudodem::Kind;
  reg.component<sudodem::triaxial::CompressionEngine>(
      Kind::Engine, "CompressionEngine",
      "SudoDEM's true-triaxial servo for a cuboid specimen between six walls: isotropic consolidation to goalx, "
      "goaly, goalz, then axial compression at strain rate 2 goalz, drained or at constant volume.");
  reg.component<sudodem::triaxial::Micromechanics>(
      Kind::Engine, "Micromechanics",
      "Packing measures for recorders: Love-Weber stress tensor, fabric tensor, coordination numbers, porosity.");
}

}  // namespace

SUDODEM_PLUGIN("Triaxial tests: CompressionEngine (consolidation and shear) and Micromechanics", registerTypes)

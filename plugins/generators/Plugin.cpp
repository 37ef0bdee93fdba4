// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"
#include "sudodem/Registrar.hpp"

#include "Grid.hpp"
#include "RandomBox.hpp"

void registerTypes(sudodem::Registrar& reg) {
  reg.add<sudodem::Grid>();
  reg.add<sudodem::RandomBox>();
}

SUDODEM_PLUGIN("Generators: regular lattices (Grid) and random placement in a box (RandomBox)", registerTypes)

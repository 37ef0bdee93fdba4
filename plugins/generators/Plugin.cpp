// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"
#include "sudodem/Registrar.hpp"

#include "Grid.hpp"
#include "LayerInserter.hpp"
#include "RandomBox.hpp"

void registerTypes(sudodem::Registrar& reg) {
  reg.add<sudodem::Grid>();
  reg.add<sudodem::RandomBox>();
  reg.add<sudodem::LayerInserter>();
}

SUDODEM_PLUGIN(
    "Generators: regular lattices (Grid), random placement in a box (RandomBox) and layer-by-layer insertion while "
    "the scene runs (LayerInserter)",
    registerTypes)

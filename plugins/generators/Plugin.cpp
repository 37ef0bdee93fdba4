// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"

#include "Grid.hpp"
#include "RandomBox.hpp"

void registerTypes(sudodem::Registrar& reg) {
  reg.component<sudodem::Grid>(sudodem::Kind::Generator, "Grid",
                               "One body at every node of a regular nx × ny × nz lattice (i fastest, then j, then "
                               "k); the body template may use i, j, k and n.");
  reg.component<sudodem::RandomBox>(sudodem::Kind::Generator, "RandomBox",
                                    "Bodies at uniformly random positions in a box, with overlaps allowed or a "
                                    "minimum gap between bounding spheres; the body template may use n.");
}

SUDODEM_PLUGIN("Generators: regular lattices (Grid) and random placement in a box (RandomBox)", registerTypes)

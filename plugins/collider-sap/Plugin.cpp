// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"

#include "InsertionSortCollider.hpp"
#include "sudodem/Registrar.hpp"

namespace {

void registerTypes(sudodem::Registrar& reg) {
  reg.component<sudodem::InsertionSortCollider>(
      sudodem::Kind::Engine, "InsertionSortCollider",
      "Sweep-and-prune broad phase: computes every body's bounds with its Bo1 functor, enlarges them by a Verlet "
      "margin and adds a potential contact for every pair of overlapping boxes (except two fixed bodies); runs only "
      "when some body may have left its enlarged box");
}

}  // namespace

SUDODEM_PLUGIN("Sweep-and-prune broad phase (InsertionSortCollider)", registerTypes)

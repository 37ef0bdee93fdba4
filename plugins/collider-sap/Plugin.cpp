// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"

#include "InsertionSortCollider.hpp"
#include "sudodem/Registrar.hpp"

namespace {

void registerTypes(sudodem::Registrar& reg) { reg.add<sudodem::InsertionSortCollider>(); }

}  // namespace

SUDODEM_PLUGIN("Sweep-and-prune broad phase (InsertionSortCollider)", registerTypes)

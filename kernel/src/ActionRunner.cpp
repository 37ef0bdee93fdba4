// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/ActionRunner.hpp"

namespace sudodem {

void ActionRunner::declare(Declaration<ActionRunner>& d) {
  d.components("actions", &ActionRunner::actions_, Kind::Action, "actions run in order each time the engine runs");
  // New periods from a stage's `set`; the counters continue, the actions are kept.
  d.changeableWhileRunning();
}

void ActionRunner::run(Scene& scene) {
  for (auto& a : actions_) a->apply(scene);
}

}  // namespace sudodem

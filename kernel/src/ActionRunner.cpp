// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/ActionRunner.hpp"

namespace sudodem {

void ActionRunner::declare(Declaration<ActionRunner>& d) {
  d.components("actions", &ActionRunner::actions_, Kind::Action, "actions run in order each time the engine runs");
}

void ActionRunner::run(Scene& scene) {
  for (auto& a : actions_) a->apply(scene);
}

bool ActionRunner::applyParams(const Params& merged) {
  // A stage's `set` carries no components (Schema::withoutComponents): keep the actions.
  auto actions = std::move(actions_);
  declaration->fill(*this, merged);
  actions_ = std::move(actions);
  return true;
}

}  // namespace sudodem

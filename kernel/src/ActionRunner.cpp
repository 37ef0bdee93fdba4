// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/ActionRunner.hpp"

namespace sudodem {

ActionRunner::ActionRunner(const Params& p) : PeriodicEngine(p) {
  for (const auto& c : p.components("actions")) actions_.push_back(std::dynamic_pointer_cast<Action>(c));
}

Schema ActionRunner::schema() {
  Schema s = PeriodicEngine::baseSchema();
  s.components("actions", Kind::Action, "actions run in order each time the engine runs");
  return s;
}

void ActionRunner::run(Scene& scene) {
  for (auto& a : actions_) a->apply(scene);
}

bool ActionRunner::applyParams(const Params& merged) {
  setPeriods(merged);
  return true;
}

}  // namespace sudodem

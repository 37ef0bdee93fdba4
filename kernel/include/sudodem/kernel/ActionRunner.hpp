// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <vector>

#include "sudodem/Action.hpp"
#include "sudodem/PeriodicEngine.hpp"

namespace sudodem {

/// Runs a list of actions periodically (SudoDEM's PyRunner for what scripts did with it:
/// quieting the packing every few steps, saving the state every 2500 steps).
class ActionRunner : public PeriodicEngine {
 public:
  static constexpr const char* kTypeName = "ActionRunner";
  static constexpr const char* kTypeDoc =
      "Runs a list of actions every iterPeriod steps, virtPeriod seconds of simulated time or realPeriod seconds of "
      "wall time (the seed's PyRunner).";
  static void declare(Declaration<ActionRunner>& d);
  void run(Scene& scene) override;
  const std::vector<std::shared_ptr<Action>>& actions() const { return actions_; }

 private:
  std::vector<std::shared_ptr<Action>> actions_;
};

}  // namespace sudodem

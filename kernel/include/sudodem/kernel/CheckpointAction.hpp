// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

#include "sudodem/Action.hpp"

namespace sudodem {

class Simulation;

/// The action "Checkpoint": writes the complete state to `file` (atomically; relative
/// paths under the output directory; "{iter}" becomes the number of steps done).
class CheckpointAction : public Action {
 public:
  explicit CheckpointAction(const Params& p);
  static Schema schema();
  void setSimulation(Simulation* sim) { sim_ = sim; }
  void check(const Scene& scene) const override;
  void apply(Scene& scene) override;

 private:
  std::string file_;
  Simulation* sim_ = nullptr;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

#include "sudodem/Action.hpp"
#include "sudodem/Declaration.hpp"

namespace sudodem {

class Simulation;

/// The action "Checkpoint": writes the complete state to `file` (atomically; relative
/// paths under the output directory; "{iter}" becomes the number of steps done).
class CheckpointAction : public Action {
 public:
  static constexpr const char* kTypeName = "Checkpoint";
  static constexpr const char* kTypeDoc =
      "Writes the complete state to a checkpoint file (atomically), from which 'sudodem-run --resume' continues or "
      "a scene starts.";
  static void declare(Declaration<CheckpointAction>& d);
  void configure() override;
  void setSimulation(Simulation* sim) { sim_ = sim; }
  void check(const Scene& scene) const override;
  void apply(Scene& scene) override;

 private:
  std::string file_;
  Simulation* sim_ = nullptr;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/CheckpointAction.hpp"

#include <stdexcept>

#include "sudodem/ParamError.hpp"
#include "sudodem/kernel/Simulation.hpp"

namespace sudodem {

void CheckpointAction::declare(Declaration<CheckpointAction>& d) {
  d.string("file", &CheckpointAction::file_, "checkpoint.sdck",
           "checkpoint file, relative to the output directory; \"{iter}\" is replaced by the number of steps done "
           "(e.g. \"ckpt-{iter}.sdck\" keeps every checkpoint, a fixed name keeps the latest)");
}

void CheckpointAction::configure() {
  if (file_.empty()) throw ParamError("/file", "'file' must not be empty");
}

void CheckpointAction::check(const Scene&) const {}

void CheckpointAction::apply(Scene& scene) {
  if (sim_ == nullptr) throw std::logic_error("Checkpoint action used outside a simulation");
  std::filesystem::path f(file_);
  if (f.is_relative() && !scene.outputDir.empty()) f = scene.outputDir / f;
  sim_->requestCheckpoint(f);
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <nlohmann/json.hpp>

#include "sudodem/Engine.hpp"

namespace sudodem {

/// Samples what regression comparisons look at (per-body state and forces, contact count,
/// kinetic energy, contact stress) after the other engines of a step ran. sudodem-run
/// appends it to the engine list for --dump-observables; it is not a registered type, so
/// scenes cannot name it and plugins never see it.
class ObservablesRecorder : public Engine {
 public:
  /// Samples after every `period`-th step and after the last one (finish()).
  explicit ObservablesRecorder(long long period);

  void run(Scene& scene) override;
  void finish(Scene& scene) override;

  /// {"fields": {...descriptions}, "samples": [{"step": ..., ...}, ...]}
  nlohmann::json document() const;

  /// One sample of the scene as it is now (also used by tests).
  static nlohmann::json sample(const Scene& scene);

 private:
  long long period_;
  long long lastSampled_ = -1;
  nlohmann::json samples_ = nlohmann::json::array();
};

}  // namespace sudodem

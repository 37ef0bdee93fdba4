// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>

#include <nlohmann/json.hpp>

#include "sudodem/Engine.hpp"

#include "ObservableSample.hpp"

namespace sudodem {

/// Samples what regression comparisons look at (per-body state and forces, contact count,
/// kinetic energy, contact stress) after the other engines of a step ran, and hands each
/// sample to a sink at once: a run's history is never held. sudodem-run appends it to the
/// engine list for --dump-observables / --observables-fd; it is not a registered type, so
/// scenes cannot name it and plugins never see it.
class ObservablesRecorder : public Engine {
 public:
  using Sink = std::function<void(const ObservableSample&)>;

  /// Samples after every `period`-th step and after the last one (finish()).
  ObservablesRecorder(long long period, Sink sink);

  void run(Scene& scene) override;
  void finish(Scene& scene) override;

  /// What each field is, for the documents that hold samples.
  static nlohmann::json fieldDescriptions();

  /// The scene as it is now; step and time are left 0.
  static ObservableSample capture(const Scene& scene);
  /// capture() as JSON (also used by tests).
  static nlohmann::json sample(const Scene& scene);

 private:
  long long period_;
  long long lastSampled_ = -1;
  Sink sink_;
  ObservableSample scratch_;
};

}  // namespace sudodem

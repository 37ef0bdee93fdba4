// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sudodem/Scene.hpp"
#include "sudodem/kernel/Dispatcher.hpp"

namespace sudodem {

/// How long a run lasts: a number of steps or an amount of simulated time.
struct RunLimit {
  long long iterations = -1;
  double time = -1;
};

/// A loaded scene ready to step: the state, the dispatch tables and the engine list.
class Simulation {
 public:
  Scene scene;
  Dispatcher dispatcher;
  RunLimit limit;
  /// The scene document with every default filled in (for provenance.json).
  nlohmann::json resolved;

  /// Measure the wall time of each engine (sudodem-run --timing).
  bool timing = false;
  std::vector<double> engineSeconds;
  std::vector<long long> engineRuns;

  /// Calls every engine's setup() (once, before the first step).
  void setup();
  /// One step: every live, activated engine in list order, then iter and time advance.
  void step();
  using Progress = std::function<void(const Simulation&, long long done, long long total)>;
  /// Runs until the limit (or an engine asks to stop); `progress` is called every step it
  /// chooses to, cheaply. Returns the number of steps run.
  long long run(const Progress& progress = {});
  /// Calls every engine's finish() (flushes outputs).
  void finish();

  /// Bodies that are not fixed (the "particles" of particle-steps per second).
  std::size_t movableBodies() const;

 private:
  bool setUp_ = false;
  bool finished_ = false;
};

}  // namespace sudodem

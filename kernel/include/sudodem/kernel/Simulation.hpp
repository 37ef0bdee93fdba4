// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sudodem/Action.hpp"
#include "sudodem/InsertionContext.hpp"
#include "sudodem/Params.hpp"
#include "sudodem/Scene.hpp"
#include "sudodem/kernel/AdaptiveThreads.hpp"
#include "sudodem/kernel/Dispatcher.hpp"

namespace sudodem {

/// How long a run lasts: a number of steps or an amount of simulated time.
struct RunLimit {
  long long iterations = -1;
  double time = -1;
  /// The steps of dt in `time`, rounded to the nearest; -1 if more than a step counter
  /// (long long) holds, about 9.2e18 (the loader refuses such limits).
  static long long stepsIn(double time, double dt);
};

/// One entry of the scene's `stages`: parameter changes and actions at its start, then
/// steps until any of its `until` conditions holds.
struct Stage {
  struct Set {
    Engine* engine = nullptr;
    std::string key;      ///< the parameter
    std::string pointer;  ///< /stages/i/set/<label.key>, for messages
    nlohmann::json value;
    /// The engine's parameters as they are once this stage's sets are applied (sets of
    /// earlier stages included), validated at load time.
    Params merged;
    nlohmann::json mergedJson;
  };
  std::string label;
  std::vector<Set> sets;
  std::vector<std::shared_ptr<Action>> actions;
  long long iterations = -1;        ///< steps in this stage
  double time = -1;                 ///< simulated time spent in this stage
  std::vector<std::string> events;  ///< raised during this stage
  /// `below` / `above`: an engine attribute ("newton.kineticEnergy") against a value,
  /// compared after every checkEvery-th step of the stage (never before its first step:
  /// bodies at rest before a fall would end a "kinetic energy below" stage at once).
  struct Threshold {
    const Engine* engine = nullptr;
    std::string attribute;
    double value = 0;
    bool below = true;
  };
  std::vector<Threshold> thresholds;
  long long checkEvery = 1;
};

/// Where a run is, for checkpoints: resumed runs continue from here.
struct RunPosition {
  std::size_t stage = 0;
  bool stageStarted = false;    ///< the stage's sets are applied
  std::size_t actionsDone = 0;  ///< of the stage's start actions
  long long stageSteps = 0;
  long long runSteps = 0;  ///< steps since the scene started (a `run` limit counts these)
};

/// A loaded scene ready to step: the state, the dispatch tables and the engine list.
class Simulation {
 public:
  Scene scene;
  Dispatcher dispatcher;
  RunLimit limit;
  std::vector<Stage> stages;
  RunPosition position;
  /// At most this many steps in this invocation (-1: no cap; sudodem-run --iterations).
  long long maxSteps = -1;
  /// With maxSteps: once the last stage ended, go on stepping with its settings until
  /// maxSteps (a finished run extended by sudodem-run --resume --iterations).
  bool extendPastStages = false;
  /// The scene document with every default filled in (for provenance.json and checkpoints).
  nlohmann::json resolved;
  /// What Scene::insertion points to: engines build bodies from templates with it.
  std::unique_ptr<InsertionContext> insertion;
  /// Kernel and plugin versions, stored in checkpoints for the record.
  nlohmann::json checkpointInfo;

  /// Measure the wall time of each engine (sudodem-run --timing).
  bool timing = false;
  std::vector<double> engineSeconds;
  std::vector<long long> engineRuns;
  /// When set, run() times each step and lets it choose the thread count of the next one
  /// (scene.threads and omp_set_num_threads): sudodem-run without --fixed-threads.
  std::unique_ptr<AdaptiveThreads> adaptiveThreads;

  /// Calls every engine's setup() (once, before the first step).
  void setup();
  /// One step: every live, activated engine in list order, then iter and time advance.
  void step();
  using Progress = std::function<void(const Simulation&, long long done, long long total)>;
  /// Runs until the limit or the end of the last stage (or an engine asks to stop);
  /// `progress` is called after every step (it decides itself when to print: keep it cheap)
  /// and once at the end. Returns the number of steps run.
  long long run(const Progress& progress = {});
  /// Calls every engine's finish() (flushes outputs).
  void finish();

  /// Writes a checkpoint of the current state: at once between steps, at the end of the
  /// step when asked from inside one (an ActionRunner), so the file holds a whole step.
  void requestCheckpoint(const std::filesystem::path& file);
  /// Writes the checkpoints requested during the last step.
  void flushCheckpoints();

  /// Bodies that are not fixed (the "particles" of particle-steps per second).
  std::size_t movableBodies() const;

  /// Engines, besides the periodic ones (recorders, actions), that write what they see
  /// (sudodem-run's observables sampler): the state is checked before they run, so that
  /// no output holds a state that blew up.
  std::vector<const Engine*> outputEngines;
  /// Throws BlowUpError, naming the step, the first body, the quantity and the likely
  /// cause, if the state blew up: a position, orientation, velocity or force is NaN or
  /// infinite (bad torques and angular velocities reach the orientation within the step),
  /// or a dynamic body on which a force acts
  /// (it touches something) moved more than its smallest radius in the step, which no
  /// contact can resolve. step() calls it after the engines of every step.
  void checkFinite() const;

 private:
  void startStage(Stage& st);
  /// Whether the stage's 'until' holds; `why` gets which condition did, for the log, and
  /// `onCap` whether it was the stage's iterations or time.
  bool stageDone(const Stage& st, std::string* why = nullptr, bool* onCap = nullptr) const;
  [[noreturn]] void reportBlowUp() const;
  std::vector<std::uint8_t> checkBefore_;  ///< per engine: check the state before it runs
  /// Per body, (smallest radius / dt)^2: the squared speed beyond which a touching body
  /// moves more than its radius in a step (infinite for fixed bodies and walls).
  void updateReach() const;
  mutable std::vector<Real> reach2_;
  mutable Real reachMin2_ = 0;  ///< the smallest of reach2_
  mutable std::uint64_t reachVersion_ = 0;
  mutable Real reachDt_ = 0;
  mutable std::vector<Real> blockSums_;  ///< checkFinite()'s partial sums
  bool setUp_ = false;
  bool finished_ = false;
  bool inStep_ = false;
  std::vector<std::filesystem::path> pending_;
};

}  // namespace sudodem

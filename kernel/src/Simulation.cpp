// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/Simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "sudodem/Engine.hpp"
#include "sudodem/kernel/ActionRunner.hpp"
#include "sudodem/kernel/CheckpointAction.hpp"
#include "sudodem/kernel/CheckpointFile.hpp"
#include "sudodem/kernel/Diagnostics.hpp"

namespace sudodem {

void Simulation::setup() {
  if (setUp_) return;
  setUp_ = true;
  Diagnostics diag(scene.sceneFile.string());
  for (std::size_t i = 0; i < scene.engines.size(); ++i) {
    try {
      scene.engines[i]->setup(scene);
    } catch (const std::exception& e) {
      // A runtime error here is e.g. an output file that cannot be opened: the user's setup,
      // not a crash.
      if (!reportException(diag, "/engines/" + std::to_string(i), scene.engines[i]->typeName, e,
                           RuntimeErrors::AsInput))
        throw;
    }
  }
  // Actions: the Checkpoint action writes through this simulation; every action checks
  // what needs the whole scene (material labels) before the first step.
  auto wire = [&](const std::shared_ptr<Action>& a, const std::string& ptr) {
    if (auto* ck = dynamic_cast<CheckpointAction*>(a.get())) ck->setSimulation(this);
    try {
      a->check(scene);
    } catch (const std::exception& e) {
      if (!reportException(diag, ptr, a->typeName, e)) throw;
    }
  };
  for (std::size_t i = 0; i < scene.engines.size(); ++i) {
    if (auto* r = dynamic_cast<ActionRunner*>(scene.engines[i].get())) {
      for (std::size_t j = 0; j < r->actions().size(); ++j)
        wire(r->actions()[j], "/engines/" + std::to_string(i) + "/actions/" + std::to_string(j));
    }
  }
  for (std::size_t i = 0; i < stages.size(); ++i) {
    for (std::size_t j = 0; j < stages[i].actions.size(); ++j)
      wire(stages[i].actions[j], "/stages/" + std::to_string(i) + "/actions/" + std::to_string(j));
  }
  diag.throwIfAny();
  engineSeconds.assign(scene.engines.size(), 0.0);
  engineRuns.assign(scene.engines.size(), 0);
}

void Simulation::step() {
  struct InStep {
    bool& flag;
    explicit InStep(bool& f) : flag(f) { flag = true; }
    ~InStep() { flag = false; }
  } inStep(inStep_);
  auto& engines = scene.engines;
  if (timing) {
    using clock = std::chrono::steady_clock;
    for (std::size_t i = 0; i < engines.size(); ++i) {
      Engine& e = *engines[i];
      if (e.dead || !e.isActivated(scene)) continue;
      const auto t0 = clock::now();
      e.run(scene);
      engineSeconds[i] += std::chrono::duration<double>(clock::now() - t0).count();
      ++engineRuns[i];
    }
  } else {
    for (auto& e : engines) {
      if (e->dead || !e->isActivated(scene)) continue;
      e->run(scene);
    }
  }
  ++scene.iter;
  scene.time += scene.dt;
}

long long Simulation::run(const Progress& progress) {
  setup();
  long long done = 0;
  auto capped = [&] { return maxSteps >= 0 && done >= maxSteps; };
  // The counters move before pending checkpoints are written: a checkpoint holds the
  // position after its step.
  auto advance = [&](long long total) {
    step();
    ++position.runSteps;
    if (!stages.empty()) ++position.stageSteps;
    ++done;
    flushCheckpoints();
    if (progress && (done & 255) == 1) progress(*this, done, total);
  };
  if (stages.empty()) {
    long long total = limit.iterations >= 0 ? limit.iterations - position.runSteps : -1;
    if (total < 0 && limit.time >= 0) {
      // Steps needed to reach the target time from now (rounded to the nearest step).
      total = static_cast<long long>(std::llround(std::max(0.0, limit.time - scene.time) / scene.dt));
    }
    if (total < 0) total = 0;
    if (maxSteps >= 0) total = std::min(total, maxSteps);
    while (done < total && !scene.stopRequested) advance(total);
    if (progress) progress(*this, done, total);
    return done;
  }
  // Stages: a rough total for the progress line (event stages count as 0).
  long long total = 0;
  for (std::size_t i = position.stage; i < stages.size(); ++i) {
    const Stage& st = stages[i];
    long long n = st.iterations >= 0 ? st.iterations : -1;
    if (st.time >= 0) {
      const auto t = static_cast<long long>(std::llround(st.time / scene.dt));
      n = n < 0 ? t : std::min(n, t);
    }
    if (n > 0) total += n;
  }
  total -= position.stageSteps;
  if (maxSteps >= 0) total = maxSteps;
  while (position.stage < stages.size() && !scene.stopRequested && !capped()) {
    Stage& st = stages[position.stage];
    if (!position.stageStarted || position.actionsDone < st.actions.size()) startStage(st);
    if (stageDone(st)) {
      ++position.stage;
      position.stageStarted = false;
      position.actionsDone = 0;
      position.stageSteps = 0;
      continue;
    }
    advance(total);
  }
  if (extendPastStages && maxSteps >= 0) {
    while (!scene.stopRequested && !capped()) advance(total);
  }
  if (progress) progress(*this, done, std::max(total, done));
  return done;
}

void Simulation::startStage(Stage& st) {
  if (!position.stageStarted) {
    for (auto& set : st.sets) {
      if (set.key == "dead") {
        set.engine->dead = set.value.get<bool>();
        set.engine->parameters["dead"] = set.value;
        continue;
      }
      if (!set.engine->applyParams(set.merged)) {
        throw InputError(scene.sceneFile.string(), set.pointer,
                         set.engine->typeName + " '" + set.engine->label + "': '" + set.key +
                             "' cannot be changed after construction");
      }
      set.engine->parameters = set.mergedJson;
    }
    // A stage waits for events raised while it runs.
    scene.events.clear();
    position.stageStarted = true;
    position.actionsDone = 0;
    position.stageSteps = 0;
  }
  // Counted before running, so that a checkpoint written by action j resumes at j + 1.
  while (position.actionsDone < st.actions.size()) {
    const std::size_t j = position.actionsDone++;
    st.actions[j]->apply(scene);
  }
}

bool Simulation::stageDone(const Stage& st) const {
  if (st.iterations >= 0 && position.stageSteps >= st.iterations) return true;
  if (st.time >= 0 && position.stageSteps >= static_cast<long long>(std::llround(st.time / scene.dt))) return true;
  for (const auto& e : st.events) {
    if (scene.events.count(e) != 0) return true;
  }
  return false;
}

namespace {
std::filesystem::path expandIter(const std::filesystem::path& f, long long iter) {
  std::string s = f.string();
  for (std::size_t at = s.find("{iter}"); at != std::string::npos; at = s.find("{iter}", at)) {
    s.replace(at, 6, std::to_string(iter));
  }
  return s;
}
}  // namespace

void Simulation::requestCheckpoint(const std::filesystem::path& file) {
  if (inStep_) {
    pending_.push_back(file);
    return;
  }
  CheckpointFile::write(expandIter(file, scene.iter), *this);
}

void Simulation::flushCheckpoints() {
  if (pending_.empty()) return;
  auto files = std::move(pending_);
  pending_.clear();
  for (const auto& f : files) CheckpointFile::write(expandIter(f, scene.iter), *this);
}

void Simulation::finish() {
  if (finished_) return;
  finished_ = true;
  for (auto& e : scene.engines) e->finish(scene);
}

std::size_t Simulation::movableBodies() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    if (!scene.bodies.isFixed(static_cast<BodyId>(i))) ++n;
  }
  return n;
}

}  // namespace sudodem

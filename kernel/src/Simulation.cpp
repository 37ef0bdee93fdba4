// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/Simulation.hpp"

#include <chrono>
#include <cmath>

#include "sudodem/Engine.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/kernel/Diagnostics.hpp"

namespace sudodem {

void Simulation::setup() {
  if (setUp_) return;
  setUp_ = true;
  Diagnostics diag(scene.sceneFile.string());
  for (std::size_t i = 0; i < scene.engines.size(); ++i) {
    try {
      scene.engines[i]->setup(scene);
    } catch (const InputError& e) {
      for (const auto& p : e.problems()) diag.error("/engines/" + std::to_string(i) + p.pointer, p.message);
    } catch (const ParamError& e) {
      diag.error("/engines/" + std::to_string(i) + e.pointer(), scene.engines[i]->typeName + ": " + e.what());
    } catch (const std::invalid_argument& e) {
      diag.error("/engines/" + std::to_string(i), scene.engines[i]->typeName + ": " + e.what());
    } catch (const std::runtime_error& e) {
      // E.g. an output file that cannot be opened: the user's setup, not a crash.
      diag.error("/engines/" + std::to_string(i), scene.engines[i]->typeName + ": " + e.what());
    }
  }
  diag.throwIfAny();
  engineSeconds.assign(scene.engines.size(), 0.0);
  engineRuns.assign(scene.engines.size(), 0);
}

void Simulation::step() {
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
  long long total = limit.iterations;
  if (total < 0 && limit.time >= 0) {
    // Steps needed to reach the target time from now (rounded to the nearest step).
    total = static_cast<long long>(std::llround(std::max(0.0, limit.time - scene.time) / scene.dt));
  }
  if (total < 0) total = 0;
  long long done = 0;
  for (; done < total && !scene.stopRequested; ++done) {
    step();
    if (progress && (done & 255) == 0) progress(*this, done + 1, total);
  }
  if (progress) progress(*this, done, total);
  return done;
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

// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/Simulation.hpp"

#include "sudodem/kernel/InteractionLoop.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

#include <omp.h>

#include "sudodem/Engine.hpp"
#include "sudodem/Log.hpp"
#include "sudodem/PeriodicEngine.hpp"
#include "sudodem/kernel/ActionRunner.hpp"
#include "sudodem/kernel/CheckpointAction.hpp"
#include "sudodem/kernel/CheckpointFile.hpp"
#include "sudodem/kernel/CriticalTimeStep.hpp"
#include "sudodem/kernel/Diagnostics.hpp"

namespace sudodem {

long long RunLimit::stepsIn(double time, double dt) {
  const double n = std::round(std::max(0.0, time) / dt);
  // LLONG_MAX as a double rounds up to 2^63, which no long long holds.
  if (!(n < 9223372036854775808.0)) return -1;
  return static_cast<long long>(n);
}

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
  checkBefore_.assign(scene.engines.size(), 0);
  for (std::size_t i = 0; i < scene.engines.size(); ++i) {
    const Engine* e = scene.engines[i].get();
    checkBefore_[i] = dynamic_cast<const PeriodicEngine*>(e) != nullptr ||
                      std::find(outputEngines.begin(), outputEngines.end(), e) != outputEngines.end();
  }
  engineSeconds.assign(scene.engines.size(), 0.0);
  engineRuns.assign(scene.engines.size(), 0);
  // The interaction loop also times its functors (sampled: cheap enough to leave on).
  for (auto& e : scene.engines) {
    if (auto* il = dynamic_cast<InteractionLoop*>(e.get())) il->timing = timing;
  }
}

void Simulation::step() {
  struct InStep {
    bool& flag;
    explicit InStep(bool& f) : flag(f) { flag = true; }
    ~InStep() { flag = false; }
  } inStep(inStep_);
  auto& engines = scene.engines;
  // The state is checked once a step, after its engines, and also before an engine that
  // writes what it sees when engines ran before it in the step; so a blown-up state never
  // reaches an output, and a step with a recorder last costs a single check.
  bool unchecked = false;
  for (std::size_t i = 0; i < engines.size(); ++i) {
    Engine& e = *engines[i];
    if (e.dead || !e.isActivated(scene)) continue;
    if (unchecked && i < checkBefore_.size() && checkBefore_[i] != 0) {
      checkFinite();
      unchecked = false;
    }
    if (timing) {
      using clock = std::chrono::steady_clock;
      const auto t0 = clock::now();
      e.run(scene);
      engineSeconds[i] += std::chrono::duration<double>(clock::now() - t0).count();
      ++engineRuns[i];
    } else {
      e.run(scene);
    }
    unchecked = true;
  }
  if (unchecked) checkFinite();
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
    if (adaptiveThreads) {
      if (const int t = adaptiveThreads->threads(); t != scene.threads) {
        scene.threads = t;
        omp_set_num_threads(t);
      }
      const auto t0 = std::chrono::steady_clock::now();
      step();
      adaptiveThreads->record(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    } else {
      step();
    }
    ++position.runSteps;
    if (!stages.empty()) ++position.stageSteps;
    ++done;
    flushCheckpoints();
    if (progress) progress(*this, done, total);
  };
  if (stages.empty()) {
    long long total = limit.iterations >= 0 ? limit.iterations - position.runSteps : -1;
    if (total < 0 && limit.time >= 0) {
      // Steps needed to reach the target time from now (rounded to the nearest step).
      total = RunLimit::stepsIn(limit.time - scene.time, scene.dt);
      if (total < 0) total = LLONG_MAX;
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
      long long t = RunLimit::stepsIn(st.time, scene.dt);
      if (t < 0) t = LLONG_MAX;
      n = n < 0 ? t : std::min(n, t);
    }
    if (n > 0) total = n > LLONG_MAX - total ? LLONG_MAX : total + n;
  }
  total -= position.stageSteps;
  if (maxSteps >= 0) total = maxSteps;
  while (position.stage < stages.size() && !scene.stopRequested && !capped()) {
    Stage& st = stages[position.stage];
    if (!position.stageStarted || position.actionsDone < st.actions.size()) startStage(st);
    std::string why;
    bool onCap = false;
    if (stageDone(st, &why, &onCap)) {
      // Said for stages that ran, so that a settling stage that hit its cap instead of its
      // threshold does not pass unnoticed.
      if (position.stageSteps > 0 || !st.thresholds.empty()) {
        const std::string text = "stage " + std::to_string(position.stage) +
                                 (st.label.empty() ? std::string() : " '" + st.label + "'") + " ended after " +
                                 std::to_string(position.stageSteps) + " steps: " + why;
        if (onCap && !st.thresholds.empty())
          log::warn(text + ", before any of its 'below'/'above' thresholds held");
        else
          log::info(text);
      }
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

namespace {
std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}
}  // namespace

bool Simulation::stageDone(const Stage& st, std::string* why, bool* onCap) const {
  auto done = [&](const std::string& reason, bool cap = false) {
    if (why != nullptr) *why = reason;
    if (onCap != nullptr) *onCap = cap;
    return true;
  };
  // Thresholds first: a stage whose threshold holds at its cap ended on the threshold.
  if (!st.thresholds.empty() && position.stageSteps > 0 && position.stageSteps % st.checkEvery == 0) {
    for (const auto& t : st.thresholds) {
      double v = 0;
      // A NaN attribute ends nothing (comparisons with NaN are false).
      if (!t.engine->attribute(t.attribute, v)) continue;
      if (t.below ? v < t.value : v > t.value) {
        return done(t.engine->label + "." + t.attribute + " = " + shortNumber(v) + (t.below ? " < " : " > ") +
                    shortNumber(t.value));
      }
    }
  }
  for (const auto& e : st.events) {
    if (scene.events.count(e) != 0) return done("event " + e);
  }
  if (st.iterations >= 0 && position.stageSteps >= st.iterations) return done("its iterations", true);
  if (st.time >= 0) {
    const long long n = RunLimit::stepsIn(st.time, scene.dt);
    if (n >= 0 && position.stageSteps >= n) return done("its time", true);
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

namespace {

// The arrays are read as flat runs of numbers (Eigen's fixed-size vectors hold no padding).
static_assert(sizeof(Vector3r) == 3 * sizeof(Real));
static_assert(sizeof(Quaternionr) == 4 * sizeof(Real));

struct Quantity {
  const char* name;
  const char* symbol;
  const std::vector<Vector3r> BodyStore::*vector;
};
// In the order a step computes them: the first bad one is nearest the cause.
constexpr Quantity kQuantities[] = {{"force", "force", &BodyStore::force},
                                    {"torque", "torque", &BodyStore::torque},
                                    {"velocity", "vel", &BodyStore::vel},
                                    {"angular velocity", "angVel", &BodyStore::angVel},
                                    {"angular momentum", "angMom", &BodyStore::angMom},
                                    {"position", "pos", &BodyStore::pos}};

std::string number(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

template <class V>
std::string valueText(const V& x, int n) {
  std::string s = "[";
  for (int k = 0; k < n; ++k) s += (k != 0 ? ", " : "") + number(x[k]);
  return s + "]";
}

bool finite(const Real* x, int n) {
  for (int k = 0; k < n; ++k) {
    if (!std::isfinite(x[k])) return false;
  }
  return true;
}

bool anyNaN(const Real* x, int n) {
  for (int k = 0; k < n; ++k) {
    if (std::isnan(x[k])) return true;
  }
  return false;
}

}  // namespace

void Simulation::updateReach() const {
  const BodyStore& b = scene.bodies;
  if (reach2_.size() == b.size() && reachVersion_ == scene.bodiesVersion && reachDt_ == scene.dt) return;
  reach2_.assign(b.size(), std::numeric_limits<Real>::infinity());
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.isFixed(static_cast<BodyId>(i)) || !b.shape[i]) continue;
    const Real r = CriticalTimeStep::smallestRadius(*b.shape[i]);
    if (std::isfinite(r) && r > 0 && scene.dt > 0) reach2_[i] = (r / scene.dt) * (r / scene.dt);
  }
  reachMin2_ = std::numeric_limits<Real>::infinity();
  for (const Real r2 : reach2_) reachMin2_ = std::min(reachMin2_, r2);
  reachVersion_ = scene.bodiesVersion;
  reachDt_ = scene.dt;
}

namespace {

/// The sum of a[0..m) in eight running sums (the processor adds two, or four, at a time),
/// combined in a fixed order: the same value for any thread count.
Real sumOf(const Real* a, std::size_t m) {
  Real s[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  std::size_t k = 0;
  for (; k + 8 <= m; k += 8) {
    for (int l = 0; l < 8; ++l) s[l] += a[k + l];
  }
  for (; k < m; ++k) s[0] += a[k];
  return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
}

/// The same for the squares.
Real sumOfSquares(const Real* a, std::size_t m) {
  Real s[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  std::size_t k = 0;
  for (; k + 8 <= m; k += 8) {
    for (int l = 0; l < 8; ++l) s[l] += a[k + l] * a[k + l];
  }
  for (; k < m; ++k) s[0] += a[k] * a[k];
  return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
}

}  // namespace

void Simulation::checkFinite() const {
  updateReach();
  const BodyStore& b = scene.bodies;
  const std::size_t n = b.size();
  if (n == 0) return;
  const Real* pos = b.pos.front().data();
  const Real* vel = b.vel.front().data();
  const Real* force = b.force.front().data();
  const Real* ori = b.ori.front().coeffs().data();
  const Real* reach2 = reach2_.data();
  const Real reachMin2 = reachMin2_;
  // A sum is NaN or infinite if a term is, so the sums of the positions, forces,
  // orientations and squared speeds stay finite while the state is (or turn infinite on an
  // absurd finite value, such as a speed above 1e154 m/s, which is reported too). The
  // arrays are summed flat, as numbers, not body by body: about one instruction a number.
  // Torque, angular velocity and momentum are not read here: the integrator turns them into
  // the orientation within the same step, so a bad one shows there (the report looks at
  // every quantity).
  // A body is also reported when it moves more than its smallest radius in a step while
  // touching something (v^2 > reach2, force not zero). No body of a block can while the
  // block's sum of squared speeds is below half the smallest reach2 (the half covers the
  // rounding of the sum): only then are the block's bodies looked at one by one, with the
  // test they always had. Comparisons with NaN are false, so a NaN sum looks too (and is
  // reported by the sum anyway).
  // Blocks of a fixed size combined in block order: the verdict is the same for any thread
  // count (overflow to infinity depends on the order).
  auto block = [&](std::size_t begin, std::size_t end, int& far) {
    const std::size_t m = end - begin;
    const Real v2sum = sumOfSquares(vel + 3 * begin, 3 * m);
    if (!(v2sum < 0.5 * reachMin2)) {
      for (std::size_t i = begin; i < end; ++i) {
        const Real* v = vel + 3 * i;
        const Real* f = force + 3 * i;
        const Real v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        const Real f1 = std::abs(f[0]) + std::abs(f[1]) + std::abs(f[2]);
        far |= static_cast<int>(v2 > reach2[i]) & static_cast<int>(f1 > 0);
      }
    }
    return (v2sum + sumOf(force + 3 * begin, 3 * m)) + (sumOf(pos + 3 * begin, 3 * m) + sumOf(ori + 4 * begin, 4 * m));
  };
  constexpr std::size_t kBlock = 4096;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  Real sum = 0;
  int far = 0;
  if (blocks > 1 && scene.threads > 1) {
    blockSums_.resize(blocks);
    Real* sums = blockSums_.data();
#pragma omp parallel for schedule(static) reduction(| : far)
    for (long long k = 0; k < static_cast<long long>(blocks); ++k) {
      const auto b0 = static_cast<std::size_t>(k) * kBlock;
      sums[k] = block(b0, std::min(n, b0 + kBlock), far);
    }
    for (std::size_t k = 0; k < blocks; ++k) sum += blockSums_[k];
  } else {
    for (std::size_t b0 = 0; b0 < n; b0 += kBlock) sum += block(b0, std::min(n, b0 + kBlock), far);
  }
  if (!std::isfinite(sum) || far != 0) reportBlowUp();
}

void Simulation::reportBlowUp() const {
  const BodyStore& b = scene.bodies;
  // A fixed body's force goes bad through a dynamic one: the first dynamic body is named.
  std::string first, firstFixed;
  std::size_t bad = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    std::string what;
    for (const auto& q : kQuantities) {
      const Vector3r& v = (b.*(q.vector))[i];
      if (finite(v.data(), 3)) continue;
      what = std::string(q.name) + " is " + (anyNaN(v.data(), 3) ? "NaN" : "infinite") + " (" + q.symbol + " = " +
             valueText(v, 3) + ")";
      break;
    }
    if (what.empty() && !finite(b.ori[i].coeffs().data(), 4)) {
      const auto& q = b.ori[i];
      what = std::string("orientation is ") + (anyNaN(q.coeffs().data(), 4) ? "NaN" : "infinite") +
             " (ori = " + valueText(std::array<Real, 4>{q.w(), q.x(), q.y(), q.z()}, 4) + ")";
    }
    if (what.empty() && i < reach2_.size() && b.vel[i].squaredNorm() > reach2_[i] && b.force[i].squaredNorm() > 0) {
      const Real speed = b.vel[i].norm();
      what = "moved " + number(speed * scene.dt) + " m in one step (|vel| = " + number(speed) + " m/s), more than " +
             "its smallest radius " + number(std::sqrt(reach2_[i]) * scene.dt) +
             " m while a force acts on it (force = " + valueText(b.force[i], 3) + "): no contact resolves that";
    }
    if (what.empty()) continue;
    ++bad;
    std::string& slot = b.isFixed(static_cast<BodyId>(i)) ? firstFixed : first;
    if (slot.empty())
      slot = "body " + std::to_string(i) + (b.label[i].empty() ? "" : " ('" + b.label[i] + "')") + " " + what;
  }
  if (first.empty()) first = firstFixed;
  if (first.empty()) {
    // Finite, but too large to compute with (the check's sums overflowed).
    for (std::size_t i = 0; i < b.size() && first.empty(); ++i) {
      const Real size = b.vel[i].squaredNorm() + b.force[i].cwiseAbs().sum() + b.pos[i].cwiseAbs().sum();
      if (!std::isfinite(size)) {
        ++bad;
        first = "body " + std::to_string(i) + " has values too large to compute with (pos = " + valueText(b.pos[i], 3) +
                ", vel = " + valueText(b.vel[i], 3) + ", force = " + valueText(b.force[i], 3) + ")";
      }
    }
    if (first.empty()) first = "a sum of the bodies' positions, velocities and forces overflows";
  }
  const std::string file = scene.sceneFile.empty() ? std::string("<scene>") : scene.sceneFile.string();
  std::string msg = file + ": the run blew up: step " + std::to_string(scene.iter) + ": " + first;
  if (bad > 1) msg += "; " + std::to_string(bad - 1) + " more bod" + (bad == 2 ? "y" : "ies") + " went bad too";
  msg += " (simulated time " + number(scene.time) + " s)";
  const CriticalTimeStep crit = CriticalTimeStep::of(scene);
  msg += "\n" + file + ": ";
  if (!crit.limited()) {
    msg += "dt = " + number(scene.dt) + " s; there is no critical time step to compare it with (" +
           CriticalTimeStep::unlimitedReason() + "): look for an absurd parameter of a material or an engine";
  } else if (scene.dt > crit.dt) {
    msg += "likely cause: dt = " + number(scene.dt) + " s is " + number(scene.dt / crit.dt) +
           " times the critical time step " + number(crit.dt) + " s (" + crit.how +
           "); the integration is unstable above it: use a smaller dt, or \"dt\": {\"auto\": 0.3}; if the "
           "critical step itself is absurdly small, check the stiffness ('young', 'Kn') and the density";
  } else {
    msg += "dt = " + number(scene.dt) + " s is below the critical time step " + number(crit.dt) + " s (" + crit.how +
           "), so the step alone does not explain it: look for an absurd parameter of a material or an engine, or "
           "bodies that overlap deeply at the start";
  }
  throw BlowUpError(scene.iter, msg);
}

std::size_t Simulation::movableBodies() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    if (!scene.bodies.isFixed(static_cast<BodyId>(i))) ++n;
  }
  return n;
}

}  // namespace sudodem

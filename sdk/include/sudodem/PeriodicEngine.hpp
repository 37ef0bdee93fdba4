// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <chrono>

#include "sudodem/Engine.hpp"

namespace sudodem {

/// An engine that runs every iterPeriod steps, virtPeriod seconds of simulated time or
/// realPeriod seconds of wall time, with SudoDEM/YADE's activation rule (see docs).
class PeriodicEngine : public Engine {
 public:
  explicit PeriodicEngine(const Params& p)
      : Engine(p),
        iterPeriod(p.integer("iterPeriod")),
        virtPeriod(p.real("virtPeriod")),
        realPeriod(p.real("realPeriod")),
        nDo(p.integer("nDo")),
        initRun(p.boolean("initRun")),
        realLast(wallClock()) {}

  long long iterPeriod;
  Real virtPeriod;
  Real realPeriod;
  long long nDo;
  bool initRun;
  long long iterLast = 0;
  Real virtLast = 0;
  Real realLast;
  long long nDone = 0;

  static double wallClock() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
  }

  bool isActivated(const Scene& s) override {
    const double now = wallClock();
    if (s.iter < iterLast) nDone = 0;
    const bool due = (virtPeriod > 0 && s.time - virtLast >= virtPeriod) ||
                     (realPeriod > 0 && now - realLast >= realPeriod) ||
                     (iterPeriod > 0 && s.iter - iterLast >= iterPeriod);
    if ((nDo < 0 || nDone < nDo) && due) {
      mark(s, now);
      return true;
    }
    if (nDone == 0) {
      mark(s, now);
      return initRun;
    }
    return false;
  }

  /// For applyParams of derived engines: takes new periods (the counters continue).
  void setPeriods(const Params& p) {
    iterPeriod = p.integer("iterPeriod");
    virtPeriod = p.real("virtPeriod");
    realPeriod = p.real("realPeriod");
    nDo = p.integer("nDo");
    initRun = p.boolean("initRun");
  }

  /// The counters; the wall-clock reference restarts at load (realPeriod counts wall time
  /// of this process). Derived engines call these first.
  void saveState(nlohmann::json& out) const override {
    out["iterLast"] = iterLast;
    out["virtLast"] = virtLast;
    out["nDone"] = nDone;
  }
  void loadState(const nlohmann::json& in) override {
    iterLast = in.at("iterLast").get<long long>();
    virtLast = in.at("virtLast").get<Real>();
    nDone = in.at("nDone").get<long long>();
    realLast = wallClock();
  }

  static Schema baseSchema() {
    Schema s = Engine::baseSchema();
    s.integer("iterPeriod", 0, "run every this many steps (0: not by steps)").min(0);
    s.real("virtPeriod", 0, "run every this much simulated time (0: not by time)").min(0).units("s");
    s.real("realPeriod", 0, "run every this much wall-clock time (0: not by wall time)").min(0).units("s");
    s.integer("nDo", -1, "run at most this many times (-1: no limit)").min(-1);
    s.boolean("initRun", false, "also run at the first step the engine sees");
    return s;
  }

 private:
  void mark(const Scene& s, double now) {
    iterLast = s.iter;
    virtLast = s.time;
    realLast = now;
    ++nDone;
  }
};

}  // namespace sudodem

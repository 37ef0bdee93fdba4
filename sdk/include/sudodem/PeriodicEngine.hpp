// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <chrono>

#include "sudodem/Engine.hpp"

namespace sudodem {

/// An engine that runs every iterPeriod steps, virtPeriod seconds of simulated time or
/// realPeriod seconds of wall time, with SudoDEM/YADE's activation rule (see docs).
class PeriodicEngine : public Engine {
 public:
  long long iterPeriod = 0;
  Real virtPeriod = 0;
  Real realPeriod = 0;
  long long nDo = -1;
  bool initRun = false;
  long long iterLast = 0;
  Real virtLast = 0;
  Real realLast = wallClock();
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

  template <class T>
  static void declareBase(Declaration<T>& d) {
    Engine::declareBase(d);
    d.integer("iterPeriod", &PeriodicEngine::iterPeriod, 0, "run every this many steps (0: not by steps)").min(0);
    d.real("virtPeriod", &PeriodicEngine::virtPeriod, 0, "run every this much simulated time (0: not by time)")
        .min(0)
        .units("s");
    d.real("realPeriod", &PeriodicEngine::realPeriod, 0, "run every this much wall-clock time (0: not by wall time)")
        .min(0)
        .units("s");
    d.integer("nDo", &PeriodicEngine::nDo, -1, "run at most this many times (-1: no limit)").min(-1);
    d.boolean("initRun", &PeriodicEngine::initRun, false, "also run at the first step the engine sees");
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

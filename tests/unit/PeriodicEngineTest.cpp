// SPDX-License-Identifier: GPL-3.0-or-later
// PeriodicEngine's activation rule is SudoDEM/YADE's (docs/components/ActionRunner.md):
// the first call only records "now" (and runs if initRun); afterwards the engine runs when
// a period has elapsed since the last activation; nDo counts that first call as well.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include "Fakes.hpp"
#include "sudodem/kernel/ComponentFactory.hpp"
#include "sudodem/kernel/Simulation.hpp"

namespace sudodem {
namespace {

using nlohmann::json;
using Iters = std::vector<long long>;

/// A simulation whose only engine is a FakePeriodic with the given parameters.
struct PeriodicRun {
  std::unique_ptr<Kernel> kernel = fakes::fakeKernel(false);
  Simulation sim;
  std::shared_ptr<fakes::FakePeriodic> engine;

  explicit PeriodicRun(json params, double dt = 1.0) {
    Diagnostics diag;
    Expression expr;
    ComponentFactory f(kernel->registry(), diag, expr);
    params["type"] = "FakePeriodic";
    engine = std::dynamic_pointer_cast<fakes::FakePeriodic>(f.build(Kind::Engine, params, "/engines/0"));
    EXPECT_TRUE(diag.ok()) << fakes::listProblems(diag.problems());
    sim.scene.dt = dt;
    if (engine) sim.scene.engines.push_back(engine);
  }
  Iters steps(int n) {
    for (int i = 0; i < n; ++i) sim.step();
    return engine ? engine->iters : Iters{};
  }
};

TEST(PeriodicEngine, IterPeriodFirstFiresAtIterP) {
  EXPECT_EQ(PeriodicRun(json{{"iterPeriod", 3}}).steps(10), (Iters{3, 6, 9}));
  EXPECT_EQ(PeriodicRun(json{{"iterPeriod", 4}}).steps(13), (Iters{4, 8, 12}));
}

TEST(PeriodicEngine, IterPeriodOneSkipsStepZero) {
  EXPECT_EQ(PeriodicRun(json{{"iterPeriod", 1}}).steps(5), (Iters{1, 2, 3, 4}));
}

TEST(PeriodicEngine, InitRunAlsoRunsAtTheFirstStep) {
  EXPECT_EQ(PeriodicRun(json{{"iterPeriod", 3}, {"initRun", true}}).steps(10), (Iters{0, 3, 6, 9}));
  EXPECT_EQ(PeriodicRun(json{{"iterPeriod", 1}, {"initRun", true}}).steps(3), (Iters{0, 1, 2}));
}

TEST(PeriodicEngine, NDoCountsTheFirstCallToo) {
  // nDone becomes 1 at step 0 (no run), 2 at step 3 (run): with nDo = 2 nothing follows.
  EXPECT_EQ(PeriodicRun(json{{"iterPeriod", 3}, {"nDo", 2}}).steps(20), (Iters{3}));
  EXPECT_EQ(PeriodicRun(json{{"iterPeriod", 3}, {"nDo", 2}, {"initRun", true}}).steps(20), (Iters{0, 3}));
  EXPECT_EQ(PeriodicRun(json{{"iterPeriod", 2}, {"nDo", 4}}).steps(20), (Iters{2, 4, 6}));
  EXPECT_EQ(PeriodicRun(json{{"iterPeriod", 2}, {"nDo", -1}}).steps(7), (Iters{2, 4, 6}));
}

TEST(PeriodicEngine, VirtPeriod) {
  // dt = 0.25 (exact in binary): the time reaches 0.5, 1.0, 1.5, 2.0 at steps 2, 4, 6, 8.
  EXPECT_EQ(PeriodicRun(json{{"virtPeriod", 0.5}}, 0.25).steps(10), (Iters{2, 4, 6, 8}));
  // Time since the last run, not multiples of the period: 0.75 with dt 0.5 fires every 2 steps.
  EXPECT_EQ(PeriodicRun(json{{"virtPeriod", 0.75}}, 0.5).steps(7), (Iters{2, 4, 6}));
}

TEST(PeriodicEngine, EitherPeriodActivates) {
  // Steps by iterPeriod 5, or time by virtPeriod 2 (dt 1): whichever comes first, and both
  // periods restart at every activation.
  EXPECT_EQ(PeriodicRun(json{{"iterPeriod", 5}, {"virtPeriod", 2.0}}, 1.0).steps(7), (Iters{2, 4, 6}));
  EXPECT_EQ(PeriodicRun(json{{"iterPeriod", 2}, {"virtPeriod", 5.0}}, 1.0).steps(7), (Iters{2, 4, 6}));
  EXPECT_EQ(PeriodicRun(json{{"iterPeriod", 3}, {"virtPeriod", 2.0}}, 0.5).steps(10), (Iters{3, 6, 9}));
}

TEST(PeriodicEngine, RealPeriod) {
  PeriodicRun r(json{{"realPeriod", 0.02}});
  r.sim.step();  // step 0 records the wall clock
  std::this_thread::sleep_for(std::chrono::milliseconds(40));
  r.sim.step();  // due
  r.sim.step();  // immediately after: not due
  EXPECT_EQ(r.engine->iters, (Iters{1}));
}

TEST(PeriodicEngine, NoPeriodNeverRuns) {
  EXPECT_TRUE(PeriodicRun(json::object()).steps(10).empty());
  EXPECT_EQ(PeriodicRun(json{{"initRun", true}}).steps(10), (Iters{0}));
}

TEST(PeriodicEngine, GoingBackInTimeRestartsTheCount) {
  PeriodicRun r(json{{"iterPeriod", 3}});
  EXPECT_EQ(r.steps(7), (Iters{3, 6}));  // iterLast = 6
  r.sim.scene.iter = 1;                  // e.g. the time was reset
  // Step 1: iter < iterLast, so nDone = 0 and this call only records "now"; then 4, 7.
  EXPECT_EQ(r.steps(7), (Iters{3, 6, 4, 7}));
}

TEST(PeriodicEngine, DeadPeriodicEngineIsSkipped) {
  EXPECT_TRUE(PeriodicRun(json{{"iterPeriod", 1}, {"dead", true}, {"initRun", true}}).steps(5).empty());
}

TEST(PeriodicEngine, SchemaDefaultsAndRanges) {
  auto k = fakes::fakeKernel(false);
  const TypeInfo* t = k->registry().find("FakePeriodic");
  ASSERT_NE(t, nullptr);
  for (const char* name : {"iterPeriod", "virtPeriod", "realPeriod", "nDo", "initRun", "dead", "label"}) {
    EXPECT_NE(t->schema.find(name), nullptr) << name;
  }
  EXPECT_EQ(fakes::deref(t->schema.find("iterPeriod")).defaultValue, 0);
  EXPECT_EQ(fakes::deref(t->schema.find("nDo")).defaultValue, -1);
  EXPECT_EQ(fakes::deref(t->schema.find("initRun")).defaultValue, false);
  Diagnostics diag;
  Expression expr;
  ComponentFactory f(k->registry(), diag, expr);
  f.build(Kind::Engine, json{{"type", "FakePeriodic"}, {"iterPeriod", -1}, {"nDo", -2}, {"virtPeriod", -0.5}}, "/e");
  EXPECT_TRUE(fakes::hasProblem(diag.problems(), "/e/iterPeriod", {">= 0"}));
  EXPECT_TRUE(fakes::hasProblem(diag.problems(), "/e/nDo", {">= -1"}));
  EXPECT_TRUE(fakes::hasProblem(diag.problems(), "/e/virtPeriod", {">= 0"}));
}

}  // namespace
}  // namespace sudodem

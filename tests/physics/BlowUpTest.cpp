// SPDX-License-Identifier: GPL-3.0-or-later
// Runs that blow up stop with the step, the body and the likely cause; the critical time
// step (PWaveTimeStep, "dt": {"auto": f}) has its closed form; run limits up to the range
// of the step counter.
//
// Closed forms (docs/user-guide.md, "The time step"): a sphere of radius r, density rho and
// a material with Young's modulus E has YADE's PWaveTimeStep r sqrt(rho/E); with explicit
// stiffnesses the step is sqrt(m/Kn), m = rho 4/3 pi r^3, Kn the largest of the scene's
// materials. Tolerance 1e-12 relative: a handful of roundings of a product and a root.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "SceneBuilder.hpp"
#include "TestKernel.hpp"
#include "sudodem/kernel/CriticalTimeStep.hpp"
#include "sudodem/kernel/Diagnostics.hpp"

namespace sudodem::test {
namespace {

using nlohmann::json;

constexpr double kR = 0.01, kRho = 2650, kYoung = 1e7;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

json law() { return {{"type", "Law2_ScGeom_FrictPhys_CundallStrack"}}; }

/// Spheres of FrictMat in a column on a floor, each starting `gap` above the one below,
/// recorded every step.
json column(const json& dt, int spheres, double gap, double young = kYoung) {
  json bodies = json::array();
  bodies.push_back({{"shape", {{"type", "Wall"}, {"axis", 2}, {"sense", 1}}}, {"pos", {0, 0, 0}}});
  for (int i = 0; i < spheres; ++i) {
    bodies.push_back({{"shape", {{"type", "Sphere"}, {"radius", kR}}}, {"pos", {0, 0, kR + i * (2 * kR + gap)}}});
  }
  json engines = sphereEngines(0.0, {0, 0, -9.81}, law(), 0.1 * kR);
  engines.push_back({{"type", "Recorder"},
                     {"iterPeriod", 1},
                     {"initRun", true},
                     {"file", "column.dat"},
                     {"columns", {"iter", "body[1].pos.z", "body[1].vel.z"}}});
  return {{"sudodem", 1},
          {"dt", dt},
          {"materials", {{{"type", "FrictMat"}, {"young", young}, {"density", kRho}, {"poisson", 0.3}}}},
          {"bodies", bodies},
          {"engines", engines},
          {"run", {{"iterations", 2000}}}};
}

std::string problemsOf(const json& doc) {
  try {
    loadScene(doc, "blowup-problems");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CriticalTimeStep, YoungMaterialGivesPWaveTimeStep) {
  auto sim = loadScene(column(json{{"auto", 0.3}}, 1, 0), "dt-auto-young");
  const double expected = 0.3 * kR * std::sqrt(kRho / kYoung);
  EXPECT_NEAR(sim->scene.dt, expected, 1e-12 * expected);
  const auto crit = CriticalTimeStep::of(sim->scene);
  EXPECT_EQ(crit.body, 1);  // the sphere; the wall is fixed
  EXPECT_TRUE(contains(crit.how, "r sqrt(rho/E) of body 1")) << crit.how;
  // The step in use is what provenance and checkpoints record.
  EXPECT_DOUBLE_EQ(sim->resolved["dt"].get<double>(), sim->scene.dt);
}

TEST(CriticalTimeStep, ExpressionPWaveTimeStep) {
  auto sim = loadScene(column("0.25*PWaveTimeStep()", 3, 0.001), "dt-expr");
  const double expected = 0.25 * kR * std::sqrt(kRho / kYoung);
  EXPECT_NEAR(sim->scene.dt, expected, 1e-12 * expected);
}

TEST(CriticalTimeStep, StiffnessMaterialGivesSqrtMassOverStiffestKn) {
  // The wall's material is ten times stiffer: a contact never exceeds the stiffer side.
  json doc = {{"sudodem", 1},
              {"dt", {{"auto", 0.5}}},
              {"materials",
               {{{"type", "RolFrictMat"}, {"label", "grain"}, {"Kn", 1e5}, {"density", kRho}},
                {{"type", "RolFrictMat"}, {"label", "wall"}, {"Kn", 1e6}}}},
              {"bodies",
               {{{"shape", {{"type", "Wall"}, {"axis", 2}, {"sense", 1}}}, {"pos", {0, 0, 0}}, {"material", "wall"}},
                {{"shape", {{"type", "Sphere"}, {"radius", kR}}}, {"pos", {0, 0, kR}}, {"material", "grain"}}}},
              {"engines", sphereEngines(0.0, {0, 0, -9.81}, {{"type", "RollingResistanceLaw"}})},
              {"run", {{"iterations", 10}}}};
  auto sim = loadScene(doc, "dt-auto-kn");
  const double m = kRho * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
  const double expected = 0.5 * std::sqrt(m / 1e6);
  EXPECT_NEAR(sim->scene.dt, expected, 1e-12 * expected);
}

TEST(CriticalTimeStep, Refusals) {
  json doc = column(json{{"auto", 0.3}}, 1, 0);
  doc["bodies"][1]["fixed"] = true;  // no dynamic body left
  EXPECT_TRUE(contains(problemsOf(doc), "needs the critical time step, but no dynamic body")) << problemsOf(doc);

  doc = column(json{{"auot", 0.3}}, 1, 0);
  const std::string misspelt = problemsOf(doc);
  EXPECT_TRUE(contains(misspelt, "/dt/auot: unknown 'dt' key 'auot'")) << misspelt;
  EXPECT_TRUE(contains(misspelt, "did you mean 'auto'")) << misspelt;

  doc = column(json{{"auto", -1}}, 1, 0);
  EXPECT_TRUE(contains(problemsOf(doc), "'auto' (the safety factor) must be > 0")) << problemsOf(doc);

  doc = column(1e-5, 1, 0);
  doc["variables"] = {{"step", "PWaveTimeStep()"}};
  EXPECT_TRUE(contains(problemsOf(doc), "it can be used in 'dt' only")) << problemsOf(doc);
}

TEST(RunLimits, IterationsUpToTheStepCounter) {
  json doc = column(1e-5, 1, 0);
  doc["run"] = json::parse(R"({"iterations": 1e18})");
  auto sim = loadScene(doc, "iterations-1e18");
  EXPECT_EQ(sim->limit.iterations, 1000000000000000000LL);
  sim->maxSteps = 3;
  EXPECT_EQ(sim->run(), 3);

  doc["run"] = json::parse(R"({"iterations": 1e19})");
  EXPECT_TRUE(contains(problemsOf(doc), "/run/iterations: 'iterations' is beyond the range of a 64-bit integer"))
      << problemsOf(doc);
  doc["run"] = json::parse(R"({"iterations": 10000000000000000000})");
  EXPECT_TRUE(contains(problemsOf(doc), "beyond the range of a 64-bit integer")) << problemsOf(doc);
}

TEST(RunLimits, TimeUpToTheStepCounter) {
  // 1e18 s of dt = 1 s are 1e18 steps: they fit, and the run goes (cut to three steps here).
  json doc = column(1.0, 1, 0);
  doc["bodies"][1]["fixed"] = true;
  doc["run"] = json::parse(R"({"time": 1e18})");
  auto sim = loadScene(doc, "time-1e18");
  sim->maxSteps = 3;
  EXPECT_EQ(sim->run(), 3);
  EXPECT_EQ(sim->scene.iter, 3);

  // Of dt = 1e-5 s they are 1e23 steps: refused.
  doc["dt"] = 1e-5;
  EXPECT_TRUE(contains(problemsOf(doc), "/run/time: 'time' = 1e+18 s is 1e+23 steps")) << problemsOf(doc);
  EXPECT_TRUE(contains(problemsOf(doc), "more than a run can count")) << problemsOf(doc);
  EXPECT_EQ(RunLimit::stepsIn(1e18, 1.0), 1000000000000000000LL);
  EXPECT_EQ(RunLimit::stepsIn(1e19, 1.0), -1);
  EXPECT_EQ(RunLimit::stepsIn(0.3, 0.1), 3);
}

/// Runs until BlowUpError; returns its message, and the step through `step`.
std::string blowUp(Simulation& sim, long long& step) {
  try {
    sim.run();
  } catch (const BlowUpError& e) {
    step = e.step();
    return e.what();
  }
  step = -1;
  return "";
}

/// The recorder's rows: they must stop before the bad step and hold finite numbers.
void expectRowsBefore(const Simulation& sim, long long step) {
  std::ifstream in(sim.scene.outputDir / "column.dat");
  std::string line;
  long long rows = 0, lastIter = -1;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    double iter = 0, z = 0, vz = 0;
    ASSERT_TRUE(ls >> iter >> z >> vz) << line;
    EXPECT_TRUE(std::isfinite(z) && std::isfinite(vz)) << line;
    lastIter = static_cast<long long>(iter);
    ++rows;
  }
  EXPECT_EQ(rows, step);
  EXPECT_EQ(lastIter, step - 1);
}

TEST(BlowUp, DtHundredTimesTheCriticalStepStopsWithTheCause) {
  auto sim = loadScene(column("100*PWaveTimeStep()", 4, 0), "blowup-dt");
  long long step = -1;
  const std::string m = blowUp(*sim, step);
  ASSERT_GT(step, 0) << "the run did not blow up";
  EXPECT_TRUE(contains(m, "the run blew up: step " + std::to_string(step) + ": body ")) << m;
  EXPECT_TRUE(contains(m, "likely cause: dt = ")) << m;
  EXPECT_TRUE(contains(m, " times the critical time step ")) << m;
  EXPECT_EQ(sim->scene.iter, step);  // stopped at once
  sim->finish();
  expectRowsBefore(*sim, step);
}

TEST(BlowUp, AbsurdYoungModulusStops) {
  auto sim = loadScene(column(1e-5, 4, 0, 1e308), "blowup-young");
  long long step = -1;
  const std::string m = blowUp(*sim, step);
  ASSERT_GE(step, 0) << "the run did not blow up";
  EXPECT_TRUE(contains(m, "the run blew up: step " + std::to_string(step) + ": body ")) << m;
  EXPECT_TRUE(contains(m, "check the stiffness")) << m;
  sim->finish();
  expectRowsBefore(*sim, step);
}

TEST(BlowUp, NamesTheFirstBadBodyAndQuantity) {
  auto sim = loadScene(column(json{{"auto", 0.3}}, 3, 0.001), "blowup-nan");
  sim->setup();
  sim->step();
  sim->scene.bodies.angVel[2].y() = std::nan("");
  sim->scene.bodies.vel[3].x() = std::numeric_limits<double>::infinity();
  try {
    sim->checkFinite();
    ADD_FAILURE() << "no BlowUpError";
  } catch (const BlowUpError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.step(), 1);
    EXPECT_TRUE(contains(m, "step 1: body 2 angular velocity is NaN (angVel = [0, NaN, 0])")) << m;
    EXPECT_TRUE(contains(m, "1 more body went bad too")) << m;
    EXPECT_TRUE(contains(m, "is below the critical time step")) << m;
  }
}

TEST(BlowUp, StableRunsAreNotStopped) {
  // The same column at a stable step settles on the floor without a word.
  auto sim = loadScene(column(json{{"auto", 0.3}}, 4, 0), "stable");
  EXPECT_EQ(sim->run(), 2000);
}

}  // namespace
}  // namespace sudodem::test

// SPDX-License-Identifier: GPL-3.0-or-later
// Stages (until iterations / time / event, set), the built-in actions and a scene that
// starts from a checkpoint, with the staged plugins.

#include <gtest/gtest.h>

#include <cmath>
#include <mutex>

#include "SceneBuilder.hpp"
#include "TestKernel.hpp"
#include "sudodem/Engine.hpp"
#include "sudodem/Registrar.hpp"
#include "sudodem/kernel/CheckpointFile.hpp"
#include "sudodem/kernel/Diagnostics.hpp"

namespace sudodem::test {
namespace {

/// Raises "<label>.hit" at the step given by `at`.
class EventAt : public Engine {
 public:
  static constexpr const char* kTypeName = "TestEventAt";
  static constexpr const char* kTypeDoc = "Raises <label>.hit at step 'at'.";
  static void declare(Declaration<EventAt>& d) {
    d.integer("at", &EventAt::at, 0, "step at which the event is raised");
  }
  void run(Scene& scene) override {
    if (scene.iter == at) scene.raise(label + ".hit");
  }
  long long at = 0;
};

Kernel& kernelWithEventEngine() {
  static std::once_flag once;
  std::call_once(once, [] { stagedKernel().registry().add<EventAt>(); });
  return stagedKernel();
}

nlohmann::json twoSpheres(double mu = 0.3) {
  return {{"sudodem", 1},
          {"dt", 1e-5},
          {"variables", {{"mu", mu}}},
          {"materials",
           {{{"type", "RolFrictMat"},
             {"label", "grain"},
             {"Kn", 1e6},
             {"Ks", 5e5},
             {"frictionAngle", "atan(mu)"},
             {"density", 2650}},
            {{"type", "RolFrictMat"}, {"label", "floor"}, {"Kn", 1e6}, {"Ks", 5e5}, {"frictionAngle", 0.6}}}},
          {"bodies",
           {{{"shape", {{"type", "Wall"}, {"axis", 2}, {"sense", 1}}},
             {"pos", {0, 0, 0}},
             {"material", "floor"},
             {"label", "floor"}},
            {{"shape", {{"type", "Sphere"}, {"radius", 0.01}}},
             {"pos", {0, 0, 0.0099}},
             {"vel", {0.1, 0, 0}},
             {"material", "grain"}},
            {{"shape", {{"type", "Sphere"}, {"radius", 0.01}}}, {"pos", {0.0199, 0, 0.0099}}, {"material", "grain"}}}},
          {"engines", sphereEngines(0.1, {0, 0, -9.81}, {{"type", "RollingResistanceLaw"}}, 1e-3)}};
}

/// Runs at most n steps (n < 0: to the end).
long long runFor(Simulation& sim, long long n) {
  sim.maxSteps = n;
  const long long done = sim.run();
  sim.maxSteps = -1;
  return done;
}

std::unique_ptr<Simulation> load(nlohmann::json doc) {
  kernelWithEventEngine();
  return loadScene(doc, "stages-test");
}

TEST(Stages, UntilIterationsAndTime) {
  auto doc = twoSpheres();
  doc["stages"] = {{{"until", {{"iterations", 10}}}}, {{"until", {{"time", 5e-5}}}}};
  auto sim = load(doc);
  EXPECT_EQ(sim->run(), 15);
  EXPECT_EQ(sim->scene.iter, 15);
  EXPECT_EQ(sim->position.stage, 2u);
}

TEST(Stages, UntilEventWithIterationCap) {
  auto doc = twoSpheres();
  doc["engines"].push_back({{"type", "TestEventAt"}, {"label", "ev"}, {"at", 7}});
  doc["stages"] = {{{"until", {{"event", "ev.hit"}, {"iterations", 100}}}},
                   {{"until", {{"event", "ev.never"}, {"iterations", 3}}}}};
  auto sim = load(doc);
  EXPECT_EQ(sim->run(), 11);  // 8 steps (indices 0..7), then the cap of 3
  EXPECT_EQ(sim->scene.iter, 11);
}

TEST(Stages, SetDeadAndPeriods) {
  auto doc = twoSpheres();
  doc["engines"][3]["label"] = "newton";
  doc["engines"].push_back(
      {{"type", "ActionRunner"}, {"label", "calm"}, {"iterPeriod", 1000}, {"actions", {{{"type", "ZeroVelocities"}}}}});
  doc["stages"] = {{{"until", {{"iterations", 5}}}},
                   {{"set", {{"newton.dead", true}, {"calm.iterPeriod", 2}}}, {"until", {{"iterations", 5}}}}};
  auto sim = load(doc);
  runFor(*sim, 3);
  sim->run();
  const Engine* newton = sim->scene.findEngine("newton");
  const Engine* calm = sim->scene.findEngine("calm");
  ASSERT_TRUE(newton != nullptr && calm != nullptr);
  EXPECT_TRUE(newton->dead);
  EXPECT_EQ(newton->parameters.at("dead"), true);
  EXPECT_EQ(calm->parameters.at("iterPeriod"), 2);
  // Newton dead: nothing moves in stage 2.
}

TEST(Stages, SetOnATypeWithoutApplyParamsIsAnInputError) {
  auto doc = twoSpheres();
  doc["stages"] = {{{"set", {{"newton.damping", 0.5}}}, {"until", {{"iterations", 5}}}}};
  try {
    load(doc);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().at(0).pointer, "/stages/0/set/newton.damping");
    EXPECT_NE(e.problems().at(0).message.find("cannot be changed after construction"), std::string::npos);
  }
}

TEST(Stages, MisspeltUntilKeyIsReported) {
  auto doc = twoSpheres();
  doc["stages"] = {{{"until", {{"evnt", "x.y"}}}}};
  try {
    load(doc);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().at(0).pointer, "/stages/0/until/evnt");
    EXPECT_NE(e.problems().at(0).message.find("did you mean 'event'"), std::string::npos) << e.problems().at(0).message;
  }
}

TEST(Actions, ZeroVelocitiesAtStageStart) {
  auto doc = twoSpheres();
  doc["stages"] = {{{"until", {{"iterations", 5}}}},
                   {{"actions", {{{"type", "ZeroVelocities"}}}}, {"until", {{"iterations", 0}}}}};
  auto sim = load(doc);
  sim->run();
  for (std::size_t i = 0; i < sim->scene.bodies.size(); ++i) {
    EXPECT_EQ(sim->scene.bodies.vel[i], Vector3r::Zero());
    EXPECT_EQ(sim->scene.bodies.angVel[i], Vector3r::Zero());
  }
}

TEST(Actions, DeleteOutsideWallsRemovesBodiesAndTheirContacts) {
  auto doc = twoSpheres();
  doc["bodies"].push_back(
      {{"shape", {{"type", "Sphere"}, {"radius", 0.01}}}, {"pos", {0, 0, -0.5}}, {"material", "grain"}});
  doc["stages"] = {{{"until", {{"iterations", 2}}}},
                   {{"actions", {{{"type", "DeleteOutsideWalls"}}}}, {"until", {{"iterations", 2}}}}};
  auto sim = load(doc);
  runFor(*sim, 2);
  ASSERT_EQ(sim->scene.bodies.size(), 4u);
  const auto version = sim->scene.bodiesVersion;
  sim->run();
  EXPECT_EQ(sim->scene.bodies.size(), 3u);
  EXPECT_GT(sim->scene.bodiesVersion, version);
  for (const auto& c : sim->scene.contacts) {
    EXPECT_LT(c.id1, 3);
    EXPECT_LT(c.id2, 3);
  }
}

TEST(Actions, SetFrictionChangesMaterialAndExistingContacts) {
  auto doc = twoSpheres(0.3);
  doc["stages"] = {{{"until", {{"iterations", 5}}}},
                   {{"actions", {{{"type", "SetFriction"}, {"material", "grain"}, {"frictionAngle", "atan(0.5)"}}}},
                    {"until", {{"iterations", 1}}}}};
  auto sim = load(doc);
  runFor(*sim, 5);
  std::size_t real = 0;
  for (const auto& c : sim->scene.contacts) real += c.isReal() ? 1 : 0;
  ASSERT_GE(real, 2u);  // sphere-sphere and sphere-floor
  sim->run();
  EXPECT_DOUBLE_EQ(sim->scene.materials[0]->parameters["frictionAngle"].get<double>(), std::atan(0.5));
  for (const auto& c : sim->scene.contacts) {
    if (!c.isReal()) continue;
    Real t = 0;
    ASSERT_TRUE(c.phys->frictionTangent(t));
    const bool withFloor = c.id1 == 0 || c.id2 == 0;
    // The smaller angle of the two materials: the floor's 0.6 rad beats atan(0.5) = 0.46 rad.
    EXPECT_DOUBLE_EQ(t, withFloor ? std::tan(std::min(0.6, std::atan(0.5))) : 0.5);
  }
}

TEST(Actions, UnknownMaterialIsReportedBeforeTheRun) {
  auto doc = twoSpheres();
  doc["stages"] = {{{"actions", {{{"type", "SetFriction"}, {"material", "grian"}, {"frictionAngle", 0.1}}}},
                    {"until", {{"iterations", 1}}}}};
  auto sim = load(doc);
  try {
    sim->setup();
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().at(0).pointer, "/stages/0/actions/0/material");
    EXPECT_NE(e.problems().at(0).message.find("did you mean 'grain'"), std::string::npos) << e.problems().at(0).message;
  }
}

TEST(Start, FromCheckpointKeepsBodiesContactsAndStepCount) {
  auto doc = twoSpheres();
  doc["run"] = {{"iterations", 20}};
  auto first = load(doc);
  first->run();
  const auto dir = freshTempDir("start-from-checkpoint");
  const auto file = dir / "state.sdck";
  CheckpointFile::write(file, *first);

  nlohmann::json next = {{"sudodem", 1},
                         {"dt", 2e-5},
                         {"start", {{"checkpoint", file.string()}}},
                         {"materials",
                          {{{"type", "RolFrictMat"},
                            {"label", "grain"},
                            {"Kn", 2e6},
                            {"Ks", 5e5},
                            {"frictionAngle", 0.1},
                            {"density", 2650}}}},
                         {"engines", sphereEngines(0.1, {0, 0, -9.81}, {{"type", "RollingResistanceLaw"}}, 1e-3)},
                         {"run", {{"iterations", 5}}}};
  auto second = load(next);
  EXPECT_EQ(second->scene.bodies.size(), first->scene.bodies.size());
  EXPECT_EQ(second->scene.contacts.size(), first->scene.contacts.size());
  EXPECT_EQ(second->scene.iter, 20);
  EXPECT_EQ(second->scene.dt, 2e-5);
  EXPECT_EQ(second->scene.materials.size(), 2u);
  EXPECT_EQ(second->scene.materials[0]->parameters["Kn"].get<double>(), 2e6);
  for (std::size_t i = 0; i < first->scene.bodies.size(); ++i)
    EXPECT_EQ(second->scene.bodies.pos[i], first->scene.bodies.pos[i]);
  // Contact history survives: the shear force of each real contact.
  for (std::size_t k = 0; k < first->scene.contacts.size(); ++k) {
    const auto& a = first->scene.contacts[k];
    const auto& b = second->scene.contacts[k];
    EXPECT_EQ(a.id1, b.id1);
    EXPECT_EQ(a.isReal(), b.isReal());
    if (a.isReal()) {
      EXPECT_EQ(a.phys->shearForce, b.phys->shearForce);
    }
  }
  EXPECT_EQ(second->run(), 5);
  EXPECT_EQ(second->scene.iter, 25);
}

}  // namespace
}  // namespace sudodem::test

// SPDX-License-Identifier: GPL-3.0-or-later
// The interaction loop and the simulation loop on a tiny hand-built scene with fake
// functors: FakeIg2 touches when centres are closer than the sum of the radii, FakeIp2 gives
// kn, FakeLaw puts (in the physics) -kn*overlap*normal on body 1 (the opposite on body 2) and the torques
// (1, 2, 3)*overlap on body 1 and (-3, -2, -1)*overlap on body 2.
#include <gtest/gtest.h>

#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "Fakes.hpp"
#include "sudodem/kernel/ComponentFactory.hpp"
#include "sudodem/kernel/InteractionLoop.hpp"
#include "sudodem/kernel/Simulation.hpp"

namespace sudodem {
namespace {

using fakes::hasProblem;
using fakes::listProblems;
using nlohmann::json;

struct LoopFixture : ::testing::Test {
  std::unique_ptr<Kernel> kernel = fakes::fakeKernel();
  json doc = fakes::minimalScene();

  LoopFixture() {
    // Body 0 touches 1 (overlap 0.5 along x) and 2 (overlap 0.25 along y); 1 and 2 do not
    // touch; 3 is far away.
    doc["bodies"] = json::parse(R"([
      {"shape": {"type": "ShapeA", "radius": 1}, "material": "a", "pos": [0, 0, 0]},
      {"shape": {"type": "ShapeA", "radius": 1}, "material": "a", "pos": [1.5, 0, 0]},
      {"shape": {"type": "ShapeA", "radius": 1}, "material": "a", "pos": [0, 1.75, 0]},
      {"shape": {"type": "ShapeA", "radius": 1}, "material": "a", "pos": [10, 0, 0]}])");
    doc["engines"] = json::parse(R"([
      {"type": "FakeResetter"},
      {"type": "InteractionLoop", "label": "loop", "physics": [{"type": "Ip2_A_A", "kn": 100}]},
      {"type": "CountingEngine", "label": "count"}])");
  }
  std::unique_ptr<Simulation> load() const {
    try {
      return kernel->loadScene(doc, "scene.json");
    } catch (const InputError& e) {
      ADD_FAILURE() << "the scene does not load:" << listProblems(e.problems());
      return nullptr;
    }
  }
  static void connectAll(Simulation& sim) {
    auto& cc = sim.scene.contacts;
    cc.insert(0, 1);
    cc.insert(2, 0);
    cc.insert(1, 2);
    cc.insert(0, 3);
  }
  static double attribute(const Simulation& sim, const std::string& label, const std::string& name) {
    double v = -1;
    EXPECT_TRUE(fakes::deref(sim.scene.findEngine(label)).attribute(name, v)) << label << "." << name;
    return v;
  }
};

TEST_F(LoopFixture, ForcesAreGatheredPerBody) {
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  connectAll(*sim);
  sim->setup();
  sim->step();
  const auto& b = sim->scene.bodies;
  EXPECT_EQ(b.force[0], Vector3r(-50, -25, 0));
  EXPECT_EQ(b.force[1], Vector3r(50, 0, 0));
  EXPECT_EQ(b.force[2], Vector3r(0, 25, 0));
  EXPECT_EQ(b.force[3], Vector3r::Zero());
  EXPECT_EQ(b.torque[0], 0.75 * Vector3r(1, 2, 3));
  EXPECT_EQ(b.torque[1], 0.5 * Vector3r(-3, -2, -1));
  EXPECT_EQ(b.torque[2], 0.25 * Vector3r(-3, -2, -1));
  EXPECT_EQ(b.torque[3], Vector3r::Zero());
  EXPECT_EQ(attribute(*sim, "loop", "realContacts"), 2.0);
  EXPECT_EQ(attribute(*sim, "loop", "potentialContacts"), 2.0);

  const Contact* c01 = sim->scene.contacts.find(0, 1);
  ASSERT_NE(c01, nullptr);
  ASSERT_TRUE(c01->isReal());
  EXPECT_EQ(c01->iterMadeReal, 0);
  EXPECT_EQ(c01->phys->force, Vector3r(-50, 0, 0));
  EXPECT_EQ(c01->phys->torque2, 0.5 * Vector3r(-3, -2, -1));
  EXPECT_EQ(c01->ig2->typeName, "Ig2_A_A");
  EXPECT_EQ(c01->law->typeName, "Law_X_X");
  EXPECT_EQ(c01->phys->kn, 100.0);
  const auto& g = static_cast<const fakes::FakeGeom&>(*c01->geom);
  EXPECT_EQ(g.first, "ShapeA");
  EXPECT_EQ(g.normal, Vector3r(1, 0, 0));
  EXPECT_EQ(g.penetrationDepth, 0.5);
  EXPECT_FALSE(fakes::deref(sim->scene.contacts.find(1, 2)).isReal());
  EXPECT_FALSE(fakes::deref(sim->scene.contacts.find(3, 0)).isReal());
}

TEST_F(LoopFixture, ForcesAreResetAndRecomputedEveryStep) {
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  connectAll(*sim);
  sim->setup();
  sim->step();
  sim->step();
  sim->step();
  // Not accumulated over steps: the resetter runs first in each step.
  EXPECT_EQ(sim->scene.bodies.force[0], Vector3r(-50, -25, 0));
  const Contact* c = sim->scene.contacts.find(0, 1);
  EXPECT_EQ(static_cast<const fakes::FakeGeom&>(*c->geom).updates, 3);
  EXPECT_EQ(c->iterMadeReal, 0) << "the physics is made once, when the contact becomes real";
}

TEST_F(LoopFixture, ContactIsResetWhenTheBodiesSeparate) {
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  connectAll(*sim);
  sim->setup();
  sim->step();
  ASSERT_TRUE(fakes::deref(sim->scene.contacts.find(0, 1)).isReal());
  sim->scene.bodies.pos[1] = Vector3r(5, 0, 0);
  sim->step();
  const Contact* c = sim->scene.contacts.find(0, 1);
  ASSERT_NE(c, nullptr) << "the loop resets a contact; removing it is the collider's job";
  EXPECT_FALSE(c->isReal());
  EXPECT_EQ(c->geom, nullptr);
  EXPECT_EQ(c->phys, nullptr);
  EXPECT_EQ(c->iterMadeReal, -1);
  EXPECT_EQ(sim->scene.bodies.force[0], Vector3r(0, -25, 0));
  EXPECT_EQ(sim->scene.bodies.force[1], Vector3r::Zero());
  EXPECT_EQ(sim->scene.bodies.torque[1], Vector3r::Zero());
  EXPECT_EQ(attribute(*sim, "loop", "realContacts"), 1.0);
  // Touching again makes it real again, with fresh physics.
  sim->scene.bodies.pos[1] = Vector3r(1.5, 0, 0);
  sim->step();
  ASSERT_TRUE(c->isReal());
  EXPECT_EQ(c->iterMadeReal, 2);
  EXPECT_EQ(static_cast<const fakes::FakeGeom&>(*c->geom).updates, 1);
}

TEST_F(LoopFixture, LawMayEndAContact) {
  doc["engines"][1]["laws"] = json::parse(R"([{"type": "Law_X_X", "maxOverlap": 0.3}])");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  connectAll(*sim);
  sim->setup();
  sim->step();
  // (0, 1) overlaps 0.5 > 0.3: the law drops it; (0, 2) overlaps 0.25 and stays.
  const Contact* c01 = sim->scene.contacts.find(0, 1);
  ASSERT_NE(c01, nullptr);
  EXPECT_FALSE(c01->isReal());
  EXPECT_EQ(c01->phys, nullptr);
  EXPECT_TRUE(fakes::deref(sim->scene.contacts.find(0, 2)).isReal());
  EXPECT_EQ(sim->scene.bodies.force[0], Vector3r(0, -25, 0));
  EXPECT_EQ(sim->scene.bodies.force[1], Vector3r::Zero());
  EXPECT_EQ(sim->scene.bodies.torque[0], 0.25 * Vector3r(1, 2, 3));
  EXPECT_EQ(attribute(*sim, "loop", "realContacts"), 1.0);
  EXPECT_EQ(sim->scene.contacts.size(), 4u);
}

TEST_F(LoopFixture, SwappedContactGathersInTheFunctorsOrder) {
  // Body 0 is a B and body 1 an A; the only Ig2 is (A, B): the contact becomes (1, 0).
  fakes::addIg2(kernel->registry(), "Ig2_A_B", "ShapeA", "ShapeB");
  fakes::addIg2(kernel->registry(), "Ig2_B_B", "ShapeB", "ShapeB");
  doc["bodies"][0]["shape"]["type"] = "ShapeB";
  doc["engines"][1].erase("physics");
  doc["engines"][1]["geometry"] = json::parse(R"(["Ig2_A_B", "Ig2_A_A", "Ig2_B_B"])");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  sim->scene.contacts.insert(0, 1);
  sim->setup();
  sim->step();
  const Contact& c = sim->scene.contacts[0];
  ASSERT_TRUE(c.isReal());
  EXPECT_EQ(c.id1, 1);
  EXPECT_EQ(c.id2, 0);
  EXPECT_EQ(c.ig2->typeName, "Ig2_A_B");
  EXPECT_EQ(static_cast<const fakes::FakeGeom&>(*c.geom).first, "ShapeA");
  EXPECT_EQ(static_cast<const fakes::FakeGeom&>(*c.geom).second, "ShapeB");
  EXPECT_EQ(sim->scene.contacts.find(0, 1), &c) << "the index still finds the swapped contact";
  // Repulsive either way: body 1 is pushed to +x, body 0 to -x (kn = 1000 by default).
  const auto& b = sim->scene.bodies;
  EXPECT_EQ(b.force[1], Vector3r(500, 0, 0));
  EXPECT_EQ(b.force[0], Vector3r(-500, 0, 0));
  EXPECT_EQ(b.torque[1], 0.5 * Vector3r(1, 2, 3));
  EXPECT_EQ(b.torque[0], 0.5 * Vector3r(-3, -2, -1));
}

TEST_F(LoopFixture, SwappedIp2GetsTheMaterialsInItsOrder) {
  fakes::addIp2(kernel->registry(), "Ip2_C_A", "MatC", "MatA");
  fakes::addIp2(kernel->registry(), "Ip2_C_C", "MatC", "MatC");
  doc["materials"] = json::parse(R"([{"type": "MatA", "label": "a"}, {"type": "MatC", "label": "c"}])");
  doc["bodies"][1]["material"] = "c";
  doc["engines"][1].erase("physics");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  sim->scene.contacts.insert(0, 1);
  sim->setup();
  sim->step();
  const Contact& c = sim->scene.contacts[0];
  ASSERT_TRUE(c.isReal());
  EXPECT_EQ(c.ip2->typeName, "Ip2_C_A");
  const auto& p = static_cast<const fakes::FakePhys&>(*c.phys);
  EXPECT_EQ(p.mat1, "MatC:c");
  EXPECT_EQ(p.mat2, "MatA:a");
}

TEST_F(LoopFixture, IterAndTimeAdvance) {
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->scene.iter, 0);
  EXPECT_EQ(sim->scene.time, 0.0);
  sim->setup();
  sim->step();
  EXPECT_EQ(sim->scene.iter, 1);
  EXPECT_DOUBLE_EQ(sim->scene.time, 0.001);
  sim->step();
  sim->step();
  EXPECT_EQ(sim->scene.iter, 3);
  EXPECT_DOUBLE_EQ(sim->scene.time, 0.003);
  auto* count = dynamic_cast<fakes::CountingEngine*>(sim->scene.findEngine("count"));
  ASSERT_NE(count, nullptr);
  EXPECT_EQ(count->iters, (std::vector<long long>{0, 1, 2})) << "engines see the 0-based index of the step";
}

TEST_F(LoopFixture, DeadEnginesAreSkipped) {
  doc["engines"] = json::parse(R"([{"type": "CountingEngine", "label": "live"},
                                   {"type": "CountingEngine", "label": "dead", "dead": true}])");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  sim->timing = true;
  sim->limit.iterations = 4;
  EXPECT_EQ(sim->run(), 4);
  EXPECT_EQ(fakes::deref(dynamic_cast<fakes::CountingEngine*>(sim->scene.findEngine("live"))).iters.size(), 4u);
  EXPECT_TRUE(fakes::deref(dynamic_cast<fakes::CountingEngine*>(sim->scene.findEngine("dead"))).iters.empty());
  ASSERT_EQ(sim->engineRuns.size(), 2u);
  EXPECT_EQ(sim->engineRuns[0], 4);
  EXPECT_EQ(sim->engineRuns[1], 0);
  EXPECT_GE(sim->engineSeconds[0], 0.0);
}

TEST_F(LoopFixture, RunForIterationsCallsSetupAndFinishOnce) {
  doc["run"] = json::parse(R"({"iterations": 5})");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  long long lastDone = -1, lastTotal = -1;
  int calls = 0;
  const long long n = sim->run([&](const Simulation&, long long done, long long total) {
    lastDone = done;
    lastTotal = total;
    ++calls;
  });
  EXPECT_EQ(n, 5);
  EXPECT_EQ(sim->scene.iter, 5);
  EXPECT_EQ(lastDone, 5);
  EXPECT_EQ(lastTotal, 5);
  EXPECT_GE(calls, 1);
  auto* count = dynamic_cast<fakes::CountingEngine*>(sim->scene.findEngine("count"));
  EXPECT_EQ(count->iters.size(), 5u);
  sim->setup();
  EXPECT_EQ(count->setups, 1);
  sim->finish();
  sim->finish();
  EXPECT_EQ(count->finishes, 1);
}

TEST_F(LoopFixture, RunForTime) {
  doc["run"] = json::parse(R"({"time": 0.01})");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->run(), 10);
  EXPECT_EQ(sim->scene.iter, 10);
  EXPECT_NEAR(sim->scene.time, 0.01, 1e-15);
}

TEST_F(LoopFixture, AnEngineMayStopTheRun) {
  doc["engines"][2]["stopAt"] = 2;
  doc["run"] = json::parse(R"({"iterations": 100})");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->run(), 3);  // steps 0, 1 and 2 (which asks to stop)
  EXPECT_EQ(sim->scene.iter, 3);
}

TEST_F(LoopFixture, SetupProblemsPointAtTheEngine) {
  doc["engines"][2]["failSetup"] = true;
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  try {
    sim->setup();
    FAIL() << "an engine's InputError in setup() must come out of Simulation::setup()";
  } catch (const InputError& e) {
    EXPECT_TRUE(hasProblem(e.problems(), "/engines/2/stopAt", {"cannot set up"}));
    EXPECT_EQ(e.problems()[0].file, "scene.json");
  }
}

// An Ig2 that offers a fused step for the law (FakeFusedIg2) is called through it, with
// every outcome handled as the separate calls are: a contact that starts touching gets its
// Ip2 (NeedsPhysics), a law that ends a contact resets it (Ended), bodies that separate
// reset it (Apart); the forces are those of the separate calls. --timing runs the functors
// one by one.
TEST_F(LoopFixture, FusedStepRunsInPlaceOfTheFunctors) {
  kernel->registry().setCurrentPlugin("fakes");
  fakes::geomFunctor<fakes::FakeFusedIg2>(kernel->registry(), "Ig2_A_A_fused", "ShapeA", "ShapeA", "GeomX",
                                          "fake Ig2 with a fused step");
  kernel->registry().setCurrentPlugin("core");
  doc["engines"][1]["laws"] = json::parse(R"([{"type": "Law_X_X", "maxOverlap": 0.3}])");
  doc["engines"][1]["geometry"] = json::parse(R"(["Ig2_A_A"])");
  auto plain = load();
  doc["engines"][1]["geometry"] = json::parse(R"(["Ig2_A_A_fused"])");
  auto fused = load();
  auto timed = load();
  ASSERT_NE(plain, nullptr);
  ASSERT_NE(fused, nullptr);
  ASSERT_NE(timed, nullptr);
  timed->timing = true;
  for (auto* sim : {plain.get(), fused.get(), timed.get()}) {
    connectAll(*sim);
    sim->setup();
  }
  auto stepAll = [&] {
    for (auto* sim : {plain.get(), fused.get(), timed.get()}) sim->step();
  };
  auto sameState = [&](const Simulation& sim) {
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(sim.scene.bodies.force[i], plain->scene.bodies.force[i]) << "body " << i;
      EXPECT_EQ(sim.scene.bodies.torque[i], plain->scene.bodies.torque[i]) << "body " << i;
    }
    for (const auto& [a, b] : std::initializer_list<std::pair<int, int>>{{0, 1}, {0, 2}, {1, 2}, {0, 3}}) {
      EXPECT_EQ(fakes::deref(sim.scene.contacts.find(a, b)).isReal(),
                fakes::deref(plain->scene.contacts.find(a, b)).isReal())
          << a << "-" << b;
    }
  };
  const long long before = fakes::FakeFusedIg2::calls.load();
  stepAll();
  // Four contacts, each through the fused step once; (0, 1) overlaps 0.5 > 0.3 (Ended),
  // (0, 2) touches (NeedsPhysics, then the law), the others are apart.
  EXPECT_EQ(fakes::FakeFusedIg2::calls.load() - before, 4);
  EXPECT_FALSE(fakes::deref(fused->scene.contacts.find(0, 1)).isReal());
  EXPECT_TRUE(fakes::deref(fused->scene.contacts.find(0, 2)).isReal());
  EXPECT_EQ(fakes::deref(fused->scene.contacts.find(0, 2)).iterMadeReal, 0);
  EXPECT_EQ(fused->scene.bodies.force[0], Vector3r(0, -25, 0));
  sameState(*fused);
  sameState(*timed);
  // (0, 2) keeps touching (Kept), then separates (Apart).
  stepAll();
  EXPECT_EQ(fakes::FakeFusedIg2::calls.load() - before, 8);
  sameState(*fused);
  for (auto* sim : {plain.get(), fused.get(), timed.get()}) sim->scene.bodies.pos[2] = Vector3r(0, 5, 0);
  stepAll();
  EXPECT_FALSE(fakes::deref(fused->scene.contacts.find(0, 2)).isReal());
  EXPECT_EQ(fakes::deref(fused->scene.contacts.find(0, 2)).geom, nullptr);
  EXPECT_EQ(fused->scene.bodies.force[0], Vector3r::Zero());
  sameState(*fused);
  sameState(*timed);
  EXPECT_EQ(fakes::FakeFusedIg2::calls.load() - before, 12) << "the timed run calls the functors one by one";
}

TEST(InteractionLoop, WithoutDispatchTablesIsAProgrammingError) {
  auto k = fakes::fakeKernel();
  Diagnostics diag;
  Expression expr;
  ComponentFactory f(k->registry(), diag, expr);
  auto e = std::dynamic_pointer_cast<Engine>(f.build(Kind::Engine, json("InteractionLoop"), "/engines/0"));
  ASSERT_NE(e, nullptr);
  Scene scene;
  EXPECT_THROW(e->run(scene), std::logic_error);
}

TEST(InteractionLoop, Schema) {
  Kernel k;
  const TypeInfo* t = k.registry().find("InteractionLoop");
  ASSERT_NE(t, nullptr);
  for (const char* name : {"geometry", "physics", "laws"}) {
    const ParamSpec* p = t->schema.find(name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_EQ(p->type, ParamType::ComponentList);
  }
  EXPECT_EQ(fakes::deref(t->schema.find("geometry")).componentKind, Kind::GeomFunctor);
  EXPECT_EQ(fakes::deref(t->schema.find("physics")).componentKind, Kind::PhysFunctor);
  EXPECT_EQ(fakes::deref(t->schema.find("laws")).componentKind, Kind::LawFunctor);
}

}  // namespace
}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>

#include "Fakes.hpp"
#include "sudodem/kernel/Dispatcher.hpp"

namespace sudodem {
namespace {

using fakes::contains;
using fakes::hasProblem;
using fakes::listProblems;
using nlohmann::json;

/// A kernel with the fake shapes and materials but no Ig2/Ip2/Law functors: each test
/// registers the ones it needs.
struct DispatchFixture : ::testing::Test {
  std::unique_ptr<Kernel> kernel = fakes::fakeKernel(false);
  json doc = fakes::minimalScene();

  Registry& reg() { return kernel->registry(); }
  std::vector<Problem> problems() const { return fakes::loadProblems(*kernel, doc); }
  std::unique_ptr<Simulation> load() const {
    try {
      return kernel->loadScene(doc, "scene.json");
    } catch (const InputError& e) {
      ADD_FAILURE() << "the scene does not load:" << listProblems(e.problems());
      return nullptr;
    }
  }
  /// Bodies far apart, one per entry: {"ShapeA", "a"}, ...
  void bodies(const std::vector<std::pair<std::string, std::string>>& shapeAndMaterial, bool fixed = false) {
    json list = json::array();
    double x = 0;
    for (const auto& [shape, mat] : shapeAndMaterial) {
      json b = {{"shape", {{"type", shape}, {"radius", 0.5}}}, {"material", mat}, {"pos", {x, 0.0, 0.0}}};
      if (shape == "FakeWall") b["shape"].erase("radius");
      if (fixed) b["fixed"] = true;
      list.push_back(b);
      x += 10;
    }
    doc["bodies"] = list;
  }
  void interactionLoop(const std::string& spec) {
    doc["engines"] = json::array({json::parse(spec)});
    doc["engines"][0]["type"] = "InteractionLoop";
  }
  /// Resolves a fresh contact with body 1 = a and body 2 = b.
  static Contact resolved(const Simulation& sim, BodyId a, BodyId b, bool* interacts = nullptr) {
    Contact c;
    c.id1 = a;
    c.id2 = b;
    const bool ok = sim.dispatcher.resolve(sim.scene, c);
    if (interacts != nullptr) *interacts = ok;
    return c;
  }
};

TEST_F(DispatchFixture, AutoPickWhenTheListsAreEmpty) {
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIg2(reg(), "Ig2_B_B", "ShapeB", "ShapeB");  // no ShapeB in the scene: not picked
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addIp2(reg(), "Ip2_C_C", "MatC", "MatC");  // no MatC in the scene: not picked
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  fakes::addLaw(reg(), "Law_Y_Y", "GeomY", "PhysY");  // no GeomY produced: not picked
  bodies({{"ShapeA", "a"}, {"ShapeA", "a"}});
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  const auto& f = sim->dispatcher.functors();
  ASSERT_EQ(f.geom.size(), 1u);
  EXPECT_EQ(f.geom[0]->typeName, "Ig2_A_A");
  ASSERT_EQ(f.phys.size(), 1u);
  EXPECT_EQ(f.phys[0]->typeName, "Ip2_A_A");
  ASSERT_EQ(f.law.size(), 1u);
  EXPECT_EQ(f.law[0]->typeName, "Law_X_X");
  ASSERT_EQ(f.bound.size(), 1u);
  EXPECT_EQ(f.bound[0]->typeName, "Bo1_A");
  // Auto-built functors get their schema defaults.
  EXPECT_EQ(fakes::deref(std::dynamic_pointer_cast<fakes::FakeIp2>(f.phys[0])).kn, 1000.0);

  const Contact c = resolved(*sim, 0, 1);
  EXPECT_EQ(c.ig2, f.geom[0].get());
  EXPECT_EQ(c.ip2, f.phys[0].get());
  EXPECT_EQ(c.law, f.law[0].get());

  const std::string d = sim->dispatcher.describe(sim->scene);
  EXPECT_TRUE(contains(d, "Ig2  (ShapeA, ShapeA) -> Ig2_A_A")) << d;
  EXPECT_TRUE(contains(d, "Law  (GeomX, PhysX) -> Law_X_X")) << d;
  EXPECT_TRUE(contains(d, "Bo1  ShapeA -> Bo1_A")) << d;
}

// An auto-picked functor is built by the ComponentFactory like a listed one: its defaults
// are validated and evaluated (an expression default becomes a number, a default out of
// range is an input error), and its parameters are recorded.
TEST_F(DispatchFixture, AutoPickedFunctorsAreBuiltByTheFactory) {
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  auto registerIp2WithDefault = [&](const json& kn) {
    Registry scratch;
    fakes::addIp2(scratch, "Ip2_A_A", "MatA", "MatA");
    TypeInfo t = fakes::deref(scratch.find("Ip2_A_A"));
    t.schema = Schema();
    t.schema.string("label", "", "name by which other parts of the scene refer to this component");
    t.schema.add("kn", ParamType::Float, kn, "normal stiffness").min(0);
    reg().add(t);
  };
  registerIp2WithDefault("2*500");
  bodies({{"ShapeA", "a"}, {"ShapeA", "a"}});
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  const auto& f = sim->dispatcher.functors();
  ASSERT_EQ(f.phys.size(), 1u);
  EXPECT_EQ(fakes::deref(std::dynamic_pointer_cast<fakes::FakeIp2>(f.phys[0])).kn, 1000.0);
  EXPECT_EQ(f.phys[0]->parameters.value("type", ""), "Ip2_A_A");
  EXPECT_EQ(f.phys[0]->parameters.value("kn", 0.0), 1000.0);

  kernel = fakes::fakeKernel(false);
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  registerIp2WithDefault(-1.0);
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/engines", {"'kn' must be >= 0, not -1"}));
  EXPECT_TRUE(hasProblem(ps, "/engines", {"Ip2_A_A would be picked automatically, but its defaults are refused"}));
}

TEST_F(DispatchFixture, ListedFunctorsAreUsedInsteadOfTheRegisteredOnes) {
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addIp2(reg(), "Ip2_A_A_other", "MatA", "MatA");  // would be ambiguous if both were picked
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  bodies({{"ShapeA", "a"}, {"ShapeA", "a"}});
  interactionLoop(R"({"physics": [{"type": "Ip2_A_A_other", "kn": 77}]})");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  const Contact c = resolved(*sim, 0, 1);
  ASSERT_NE(c.ip2, nullptr);
  EXPECT_EQ(c.ip2->typeName, "Ip2_A_A_other");
  EXPECT_EQ(static_cast<const fakes::FakeIp2*>(c.ip2)->kn, 77.0);
}

TEST_F(DispatchFixture, Ig2IsSwappedForTheReversedPair) {
  // Only (ShapeA, ShapeB) exists; a contact whose body 1 is the B must swap its bodies.
  fakes::addIg2(reg(), "Ig2_A_B", "ShapeA", "ShapeB");
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIg2(reg(), "Ig2_B_B", "ShapeB", "ShapeB");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  bodies({{"ShapeB", "a"}, {"ShapeA", "a"}, {"ShapeA", "a"}});
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  // (0: B, 1: A) -> swapped to (1, 0).
  const Contact c = resolved(*sim, 0, 1);
  ASSERT_NE(c.ig2, nullptr);
  EXPECT_EQ(c.ig2->typeName, "Ig2_A_B");
  EXPECT_EQ(c.id1, 1);
  EXPECT_EQ(c.id2, 0);
  // (1: A, 2: A) -> the symmetric functor, order kept.
  const Contact s = resolved(*sim, 1, 2);
  EXPECT_EQ(s.ig2->typeName, "Ig2_A_A");
  EXPECT_EQ(s.id1, 1);
  EXPECT_EQ(s.id2, 2);
  const std::string d = sim->dispatcher.describe(sim->scene);
  EXPECT_TRUE(contains(d, "Ig2_A_B")) << d;
}

TEST_F(DispatchFixture, Ig2WhoseFirstTypeSortsLastIsSwappedTheOtherWay) {
  // Registered as (ShapeB, ShapeA): a contact (A, B) swaps, a contact (B, A) does not.
  fakes::addIg2(reg(), "Ig2_B_A", "ShapeB", "ShapeA");
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIg2(reg(), "Ig2_B_B", "ShapeB", "ShapeB");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  bodies({{"ShapeA", "a"}, {"ShapeB", "a"}, {"ShapeB", "a"}, {"ShapeA", "a"}});
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  const Contact ab = resolved(*sim, 0, 1);  // (A, B)
  EXPECT_EQ(ab.ig2->typeName, "Ig2_B_A");
  EXPECT_EQ(ab.id1, 1);
  EXPECT_EQ(ab.id2, 0);
  const Contact ba = resolved(*sim, 2, 3);  // (B, A)
  EXPECT_EQ(ba.ig2->typeName, "Ig2_B_A");
  EXPECT_EQ(ba.id1, 2);
  EXPECT_EQ(ba.id2, 3);
}

TEST_F(DispatchFixture, Ip2IsSwappedForTheReversedMaterialPair) {
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIp2(reg(), "Ip2_C_A", "MatC", "MatA");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addIp2(reg(), "Ip2_C_C", "MatC", "MatC");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  doc["materials"] = json::parse(R"([{"type": "MatA", "label": "a"}, {"type": "MatC", "label": "c"}])");
  bodies({{"ShapeA", "a"}, {"ShapeA", "c"}});
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  const Contact c = resolved(*sim, 0, 1);  // materials (MatA, MatC)
  ASSERT_NE(c.ip2, nullptr);
  EXPECT_EQ(c.ip2->typeName, "Ip2_C_A");
  EXPECT_TRUE(c.ip2Swapped);
}

TEST_F(DispatchFixture, BaseTypeFallback) {
  // MatB stands in for MatA and ShapeC for ShapeA: functors for A cover them.
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  doc["materials"] = json::parse(R"([{"type": "MatB", "label": "b"}])");
  bodies({{"ShapeC", "b"}, {"ShapeA", "b"}, {"ShapeC", "b"}});
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  const Contact cc = resolved(*sim, 0, 2);
  EXPECT_EQ(cc.ig2->typeName, "Ig2_A_A");
  EXPECT_EQ(cc.ip2->typeName, "Ip2_A_A");
  EXPECT_NE(cc.law, nullptr);
  const Contact ca = resolved(*sim, 0, 1);
  EXPECT_EQ(ca.ig2->typeName, "Ig2_A_A");
  // ShapeC has no bound functor of its own: it gets ShapeA's.
  const auto shapes = reg().namesOfKind(Kind::Shape);
  const auto c = static_cast<std::size_t>(std::find(shapes.begin(), shapes.end(), "ShapeC") - shapes.begin());
  ASSERT_NE(sim->scene.boundFunctors[c], nullptr);
  EXPECT_EQ(sim->scene.boundFunctors[c]->typeName, "Bo1_A");
}

TEST_F(DispatchFixture, TheNearestTypeWinsOverABase) {
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addIp2(reg(), "Ip2_B_B", "MatB", "MatB", "PhysY");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  fakes::addLaw(reg(), "Law_X_Y", "GeomX", "PhysY");
  doc["materials"] = json::parse(R"([{"type": "MatB", "label": "b"}, {"type": "MatA", "label": "a"}])");
  bodies({{"ShapeA", "b"}, {"ShapeA", "b"}, {"ShapeA", "a"}});
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  const Contact bb = resolved(*sim, 0, 1);
  EXPECT_EQ(bb.ip2->typeName, "Ip2_B_B");
  EXPECT_EQ(bb.law->typeName, "Law_X_Y");  // PhysY: its own law, not the base's
  const Contact ba = resolved(*sim, 1, 2);
  EXPECT_EQ(ba.ip2->typeName, "Ip2_A_A");  // (MatB, MatA): only the base pair fits
  EXPECT_EQ(ba.law->typeName, "Law_X_X");
}

TEST_F(DispatchFixture, LawForABasePhysicsType) {
  // PhysY stands in for PhysX: the law for PhysX covers the Ip2 that produces PhysY.
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA", "PhysY");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  bodies({{"ShapeA", "a"}, {"ShapeA", "a"}});
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(resolved(*sim, 0, 1).law->typeName, "Law_X_X");
}

TEST_F(DispatchFixture, AmbiguousIg2IsAnError) {
  fakes::addIg2(reg(), "Ig2_A_B", "ShapeA", "ShapeB");
  fakes::addIg2(reg(), "Ig2_A_B_too", "ShapeA", "ShapeB");
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIg2(reg(), "Ig2_B_B", "ShapeB", "ShapeB");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  bodies({{"ShapeA", "a"}, {"ShapeB", "a"}});
  interactionLoop("{}");
  EXPECT_TRUE(hasProblem(problems(), "/engines/0",
                         {"two geometry functors fit the shape pair (ShapeA, ShapeB)", "Ig2_A_B", "Ig2_A_B_too"}));
}

TEST_F(DispatchFixture, AmbiguityThroughBaseTypesIsAnError) {
  // For (MatB, MatB), (MatA, MatB) and (MatB, MatA) are equally near.
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIp2(reg(), "Ip2_A_B", "MatA", "MatB");
  fakes::addIp2(reg(), "Ip2_B_A", "MatB", "MatA");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  doc["materials"] = json::parse(R"([{"type": "MatB", "label": "b"}])");
  bodies({{"ShapeA", "b"}, {"ShapeA", "b"}});
  EXPECT_TRUE(hasProblem(problems(), "/engines",
                         {"two physics functors fit the material pair (MatB 'b', MatB 'b')", "Ip2_A_B", "Ip2_B_A"}));
}

TEST_F(DispatchFixture, AmbiguousLawIsAnError) {
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  fakes::addLaw(reg(), "Law_X_X_too", "GeomX", "PhysX");
  bodies({{"ShapeA", "a"}, {"ShapeA", "a"}});
  EXPECT_TRUE(hasProblem(problems(), "/engines", {"two laws fit (GeomX, PhysX)", "Law_X_X", "Law_X_X_too"}));
}

TEST_F(DispatchFixture, MissingIg2NamesThePairAndTheRegisteredFunctors) {
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIg2(reg(), "Ig2_B_B", "ShapeB", "ShapeB");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  bodies({{"ShapeA", "a"}, {"ShapeB", "a"}});
  // Auto-picked: the message lists what is registered.
  auto ps = problems();
  EXPECT_TRUE(hasProblem(
      ps, "/engines",
      {"no geometry functor (Ig2) for the shape pair (ShapeA, ShapeB)", "registered Ig2 functors: Ig2_A_A, Ig2_B_B"}))
      << listProblems(ps);
  // Listed: the message says the list lacks it, and still names the registered ones.
  doc["engines"] =
      json::parse(R"([{"type": "FakeResetter"}, {"type": "InteractionLoop", "geometry": ["Ig2_A_A", "Ig2_B_B"]}])");
  ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/engines/1/geometry", {"(ShapeA, ShapeB) in the list given", "Ig2_A_A, Ig2_B_B"}));
}

TEST_F(DispatchFixture, MissingIp2NamesTheMaterialPair) {
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addIp2(reg(), "Ip2_C_C", "MatC", "MatC");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  doc["materials"] = json::parse(R"([{"type": "MatA", "label": "steel"}, {"type": "MatC", "label": "rubber"}])");
  bodies({{"ShapeA", "steel"}, {"ShapeA", "rubber"}});
  EXPECT_TRUE(
      hasProblem(problems(), "/engines",
                 {"no physics functor (Ip2) for the material pair (MatA 'steel', MatC 'rubber')", "Ip2_A_A, Ip2_C_C"}));
}

TEST_F(DispatchFixture, MissingLawNamesGeometryAndPhysics) {
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA", "GeomY");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  bodies({{"ShapeA", "a"}, {"ShapeA", "a"}});
  auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/engines",
                         {"no contact law for geometry GeomY (from Ig2_A_A) with physics PhysX (from Ip2_A_A)",
                          "registered laws: Law_X_X"}))
      << listProblems(ps);
}

TEST_F(DispatchFixture, MissingBoundFunctor) {
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  bodies({{"ShapeA", "a"}, {"ShapeA", "a"}});
  doc["engines"] = json::parse(R"([{"type": "FakeCollider", "bounders": ["Bo1_B"]}])");
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/bounders", {"no bound functor (Bo1) for shape ShapeA", "Bo1_A"}));
}

TEST_F(DispatchFixture, TwoFixedBodiesNeedNoFunctor) {
  // Walls never meet walls, and a scene of fixed bodies needs nothing at all.
  fakes::addIg2(reg(), "Ig2_Wall_A", "FakeWall", "ShapeA");
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  bodies({{"FakeWall", "a"}, {"FakeWall", "a"}, {"ShapeA", "a"}});
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  bool interacts = true;
  const Contact ww = resolved(*sim, 0, 1, &interacts);
  EXPECT_FALSE(interacts);
  EXPECT_EQ(ww.ig2, nullptr);
  // (A, wall) -> swapped so that the wall is body 1, as the functor expects.
  const Contact aw = resolved(*sim, 2, 0, &interacts);
  EXPECT_TRUE(interacts);
  EXPECT_EQ(aw.ig2->typeName, "Ig2_Wall_A");
  EXPECT_EQ(aw.id1, 0);
  EXPECT_EQ(aw.id2, 2);
  const Contact wa = resolved(*sim, 0, 2, &interacts);
  EXPECT_TRUE(interacts);
  EXPECT_EQ(wa.id1, 0);
  EXPECT_EQ(wa.id2, 2);
}

TEST_F(DispatchFixture, AllFixedBodiesNeedNoFunctors) {
  bodies({{"ShapeA", "a"}, {"ShapeB", "a"}, {"FakeWall", "a"}}, true);
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  bool interacts = true;
  resolved(*sim, 0, 1, &interacts);
  EXPECT_FALSE(interacts);
}

/// An Ip2 functor whose stiffness has no default.
class Ip2NeedsKn : public fakes::FakeIp2 {
 public:
  static void declare(Declaration<Ip2NeedsKn>& d) {
    d.real("kn", &Ip2NeedsKn::kn, 0, "normal stiffness").required().units("N/m");
  }
};

TEST_F(DispatchFixture, AutoPickedFunctorWithARequiredParameterIsAnInputError) {
  // Auto-picking cannot invent a required value: that must be an input error naming the
  // functor and the parameter (list it with a value), not an exception from deep inside.
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::physFunctor<Ip2NeedsKn>(reg(), "Ip2_NeedsKn", "MatA", "MatA", "PhysX", "an Ip2 without defaults");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  bodies({{"ShapeA", "a"}, {"ShapeA", "a"}});
  std::vector<Problem> ps;
  try {
    kernel->loadScene(doc, "scene.json");
    ADD_FAILURE() << "the scene should not load";
  } catch (const InputError& e) {
    ps = e.problems();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
  }
  bool named = false;
  for (const auto& p : ps) named = named || (contains(p.message, "Ip2_NeedsKn") && contains(p.message, "'kn'"));
  EXPECT_TRUE(named) << listProblems(ps);
  // Listed with a value, it is fine.
  interactionLoop(R"({"physics": [{"type": "Ip2_NeedsKn", "kn": 5}]})");
  EXPECT_NE(load(), nullptr);
}

// A third-party plugin brings its own chain (geometry GeomH, physics PhysH for MatC, a law
// for the two) with an Ig2 for the same shape pair. For a scene of MatA only one chain is
// complete, so adding the plugin must not make the automatic choice ambiguous.
TEST_F(DispatchFixture, OnlyCompleteChainsCompete) {
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  reg().declareType("GeomH", {});
  reg().declareType("PhysH", {});
  fakes::addIg2(reg(), "Ig2_A_A_Hertz", "ShapeA", "ShapeA", "GeomH");
  fakes::addIp2(reg(), "Ip2_C_C_Hertz", "MatC", "MatC", "PhysH");
  fakes::addLaw(reg(), "Law_H_H", "GeomH", "PhysH");
  bodies({{"ShapeA", "a"}, {"ShapeA", "a"}});
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  const Contact c = resolved(*sim, 0, 1);
  ASSERT_NE(c.ig2, nullptr);
  EXPECT_EQ(c.ig2->typeName, "Ig2_A_A");
  EXPECT_EQ(c.law->typeName, "Law_X_X");
  // Only the picked functors are built.
  const auto& f = sim->dispatcher.functors();
  ASSERT_EQ(f.geom.size(), 1u);
  ASSERT_EQ(f.law.size(), 1u);

  // The same registry with the plugin's material: its chain is the complete one.
  doc["materials"] = json::parse(R"([{"type": "MatC", "label": "c"}])");
  bodies({{"ShapeA", "c"}, {"ShapeA", "c"}});
  sim = load();
  ASSERT_NE(sim, nullptr);
  const Contact h = resolved(*sim, 0, 1);
  ASSERT_NE(h.ig2, nullptr);
  EXPECT_EQ(h.ig2->typeName, "Ig2_A_A_Hertz");
  EXPECT_EQ(h.ip2->typeName, "Ip2_C_C_Hertz");
  EXPECT_EQ(h.law->typeName, "Law_H_H");
}

// A geometry type that stands in for GeomX completes the GeomX chain too, but through a
// base: the chain whose law takes the geometry exactly is nearer and wins.
TEST_F(DispatchFixture, TheNearerCompleteChainWins) {
  reg().declareType("GeomXH", {"GeomX"});
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIg2(reg(), "Ig2_A_A_H", "ShapeA", "ShapeA", "GeomXH");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  bodies({{"ShapeA", "a"}, {"ShapeA", "a"}});
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(resolved(*sim, 0, 1).ig2->typeName, "Ig2_A_A");
}

TEST_F(DispatchFixture, TwoEquallyNearCompleteChainsAreListed) {
  reg().declareType("GeomH", {});
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIg2(reg(), "Ig2_A_A_H", "ShapeA", "ShapeA", "GeomH");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  fakes::addLaw(reg(), "Law_H_X", "GeomH", "PhysX");
  bodies({{"ShapeA", "a"}, {"ShapeA", "a"}});
  EXPECT_TRUE(hasProblem(
      problems(), "/engines",
      {"two geometry functors fit the shape pair (ShapeA, ShapeA)", "Ig2_A_A -> GeomX + Ip2_A_A -> PhysX -> Law_X_X",
       "Ig2_A_A_H -> GeomH + Ip2_A_A -> PhysX -> Law_H_X", "choose one by listing"}));
  // Listing the geometry functor settles it.
  interactionLoop(R"({"geometry": ["Ig2_A_A_H"]})");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(resolved(*sim, 0, 1).law->typeName, "Law_H_X");
}

// Of two physics functors for a material pair, the one whose physics has a law for the
// geometry in use counts.
TEST_F(DispatchFixture, PhysicsWithoutALawDoesNotCompete) {
  reg().declareType("PhysH", {});
  fakes::addIg2(reg(), "Ig2_A_A", "ShapeA", "ShapeA");
  fakes::addIp2(reg(), "Ip2_A_A", "MatA", "MatA");
  fakes::addIp2(reg(), "Ip2_A_A_H", "MatA", "MatA", "PhysH");
  fakes::addLaw(reg(), "Law_X_X", "GeomX", "PhysX");
  bodies({{"ShapeA", "a"}, {"ShapeA", "a"}});
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(resolved(*sim, 0, 1).ip2->typeName, "Ip2_A_A");
}

TEST_F(DispatchFixture, NoBodiesNeedNoFunctors) {
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_TRUE(sim->dispatcher.functors().geom.empty());
}

}  // namespace
}  // namespace sudodem

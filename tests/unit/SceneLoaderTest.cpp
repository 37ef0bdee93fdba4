// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "Fakes.hpp"
#include "TestKernel.hpp"
#include "sudodem/kernel/SceneLoader.hpp"

namespace sudodem {
namespace {

using fakes::contains;
using fakes::hasProblem;
using fakes::listProblems;
using nlohmann::json;

/// Loads scenes into a kernel that knows only the fakes.
struct SceneLoaderFixture : ::testing::Test {
  std::unique_ptr<Kernel> kernel = fakes::fakeKernel();
  json doc = fakes::minimalScene();

  std::vector<Problem> problems() const { return fakes::loadProblems(*kernel, doc); }
  std::unique_ptr<Simulation> load() const {
    try {
      return kernel->loadScene(doc, "scene.json");
    } catch (const InputError& e) {
      ADD_FAILURE() << "the scene does not load:" << listProblems(e.problems());
      return nullptr;
    }
  }
  void bodies(const std::string& text) { doc["bodies"] = json::parse(text); }
};

// A body of shape A with radius 0.5 at the origin, of material "a".
const char* const kBall = R"({"shape": {"type": "ShapeA", "radius": 0.5}, "material": "a", "pos": [0, 0, 0]})";

TEST_F(SceneLoaderFixture, MinimalSceneLoads) {
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->scene.dt, 0.001);
  EXPECT_EQ(sim->scene.dimension, 3);
  EXPECT_EQ(sim->scene.seed, 0u);
  EXPECT_EQ(sim->limit.iterations, 1);
  EXPECT_EQ(sim->scene.sceneFile, "scene.json");
  ASSERT_EQ(sim->scene.materials.size(), 1u);
  EXPECT_EQ(sim->scene.materials[0]->label, "a");
  EXPECT_EQ(sim->scene.materials[0]->density, 1000.0);
  // The resolved scene has every default filled in.
  EXPECT_EQ(sim->resolved["materials"][0]["stiffness"], 1e5);
  EXPECT_EQ(sim->resolved["seed"], 0);
  EXPECT_EQ(sim->resolved["dimension"], 3);
}

TEST_F(SceneLoaderFixture, DocumentMustBeAnObject) {
  doc = json::array();
  EXPECT_TRUE(hasProblem(problems(), "", {"a scene must be a JSON object, not an array"}));
}

TEST_F(SceneLoaderFixture, MissingFormatVersion) {
  doc.erase("sudodem");
  EXPECT_TRUE(hasProblem(problems(), "", {"missing required key 'sudodem'", "\"sudodem\": 1"}));
}

TEST_F(SceneLoaderFixture, WrongFormatVersion) {
  doc["sudodem"] = 2;
  EXPECT_TRUE(hasProblem(problems(), "/sudodem", {"scene format version 1, not 2"}));
  doc["sudodem"] = "1";
  EXPECT_TRUE(hasProblem(problems(), "/sudodem", {"version 1, not \"1\""}));
}

TEST_F(SceneLoaderFixture, MissingTimeStep) {
  doc.erase("dt");
  EXPECT_TRUE(hasProblem(problems(), "", {"missing required key 'dt'"}));
}

TEST_F(SceneLoaderFixture, TimeStepMustBePositive) {
  doc["dt"] = -1e-3;
  EXPECT_TRUE(hasProblem(problems(), "/dt", {"'dt' must be > 0"}));
  doc["dt"] = 0;
  EXPECT_TRUE(hasProblem(problems(), "/dt", {"'dt' must be > 0"}));
  doc["dt"] = "-2*1e-3";
  EXPECT_TRUE(hasProblem(problems(), "/dt", {"'dt' must be > 0"}));
  doc["dt"] = true;
  EXPECT_TRUE(hasProblem(problems(), "/dt", {"'dt' must be a number or an expression string"}));
}

TEST_F(SceneLoaderFixture, TimeStepMayBeAnExpression) {
  doc["dt"] = "0.2*0.01";
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_DOUBLE_EQ(sim->scene.dt, 0.002);
}

TEST_F(SceneLoaderFixture, UnknownTopLevelKeyWithDidYouMean) {
  doc["engine"] = json::array();
  doc["varaibles"] = json::object();
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/engine",
                         {"unknown top-level key 'engine'", "did you mean 'engines'?",
                          "(valid: sudodem, description, dimension, seed, variables"}));
  EXPECT_TRUE(hasProblem(ps, "/varaibles", {"did you mean 'variables'?"}));
}

TEST_F(SceneLoaderFixture, EveryProblemIsReportedAtOnce) {
  doc["sudodem"] = 3;
  doc.erase("dt");
  doc["colour"] = 1;
  doc["engines"] = json::parse(R"([{"type": "CountingEngine", "stopat": 3}])");
  const auto ps = problems();
  EXPECT_EQ(ps.size(), 4u) << listProblems(ps);
  EXPECT_TRUE(hasProblem(ps, "/sudodem", {"version"}));
  EXPECT_TRUE(hasProblem(ps, "", {"'dt'"}));
  EXPECT_TRUE(hasProblem(ps, "/colour", {"unknown top-level key"}));
  EXPECT_TRUE(hasProblem(ps, "/engines/0/stopat", {"did you mean 'stopAt'?"}));
  for (const auto& p : ps) EXPECT_EQ(p.file, "scene.json");
}

TEST_F(SceneLoaderFixture, DescriptionMustBeAString) {
  doc["description"] = 5;
  EXPECT_TRUE(hasProblem(problems(), "/description", {"must be a string"}));
  doc["description"] = "a scene";
  EXPECT_NE(load(), nullptr);
}

TEST_F(SceneLoaderFixture, VariablesInAnyOrder) {
  // JSON objects are sorted by key, so "a" is seen before the "z" it depends on.
  doc["variables"] = json::parse(R"js({"a": "z*2", "m": "a + z", "z": 1.5, "w": "atan(0.3)"})js");
  doc["dt"] = "a*1e-3";
  bodies(R"([{"shape": {"type": "ShapeA", "radius": "0.1*z"}, "material": "a", "pos": ["m", "w", "-a"]}])");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_DOUBLE_EQ(sim->scene.dt, 0.003);
  ASSERT_EQ(sim->scene.bodies.size(), 1u);
  EXPECT_DOUBLE_EQ(sim->scene.bodies.pos[0].x(), 4.5);
  EXPECT_DOUBLE_EQ(sim->scene.bodies.pos[0].y(), std::atan(0.3));
  EXPECT_DOUBLE_EQ(sim->scene.bodies.pos[0].z(), -3.0);
  EXPECT_DOUBLE_EQ(std::static_pointer_cast<fakes::FakeBall>(sim->scene.bodies.shape[0])->radius, 0.15);
}

TEST_F(SceneLoaderFixture, VariableCyclesAreReportedAtEachVariable) {
  doc["variables"] = json::parse(R"({"ok": 1, "p": "q + ok", "q": "p + 1", "self": "self * 2"})");
  const auto ps = problems();
  EXPECT_EQ(ps.size(), 3u) << listProblems(ps);
  EXPECT_TRUE(hasProblem(ps, "/variables/p", {"cycle", "p -> q -> p"}));
  EXPECT_TRUE(hasProblem(ps, "/variables/q", {"cycle", "q -> p -> q"}));
  EXPECT_TRUE(hasProblem(ps, "/variables/self", {"cycle", "self -> self"}));
}

TEST_F(SceneLoaderFixture, VariableThatUsesACycleIsReported) {
  doc["variables"] = json::parse(R"({"x": "p * 2", "p": "q + 1", "q": "p + 1"})");
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/variables/x", {"cycle", "x -> p -> q -> p"}));
  EXPECT_TRUE(hasProblem(ps, "/variables/p", {"cycle"}));
}

TEST_F(SceneLoaderFixture, UnknownNameBehindAnotherVariableIsReportedWhereItIsWritten) {
  doc["variables"] = json::parse(R"({"a": "b + 1", "b": "zz + 1"})");
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/variables/b", {"unknown name 'zz'"}));
  for (const auto& p : ps) EXPECT_FALSE(contains(p.message, "cycle")) << p.pointer << ": " << p.message;
}

TEST_F(SceneLoaderFixture, UnknownFunctionInAVariableGetsASuggestion) {
  // The same typo in a body's field suggests 'sqrt' (see ExpressionTest); in 'variables'
  // the suggestion must consider the functions as well as the variable names.
  doc["variables"] = json::parse(R"js({"a": "sqr(4)", "b": 2})js");
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/variables/a", {"'sqr'", "did you mean 'sqrt'"}));
}

TEST_F(SceneLoaderFixture, UsingABrokenVariablePointsAtItsDefinition) {
  doc["variables"] = json::parse(R"({"bad": "nope + 1", "good": 2})");
  bodies(R"([{"shape": {"type": "ShapeA", "radius": "good / 4"}, "material": "a", "pos": ["bad", 0, 0]}])");
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/variables/bad", {"unknown name 'nope'"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/0/pos/0", {"'bad'", "/variables/bad"}));
  EXPECT_EQ(ps.size(), 2u) << listProblems(ps);
}

TEST_F(SceneLoaderFixture, BadVariables) {
  doc["variables"] = json::parse(R"({"2x": 1, "v": [1, 2], "inf": "1/0", "typo": "ok2 + 1", "ok": 2})");
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/variables/2x", {"variable names are letters, digits and '_'"}));
  EXPECT_TRUE(hasProblem(ps, "/variables/v", {"must be a number or an expression string, not an array"}));
  EXPECT_TRUE(hasProblem(ps, "/variables/inf", {"non-finite"}));
  EXPECT_TRUE(hasProblem(ps, "/variables/typo", {"unknown name 'ok2'", "did you mean 'ok'?"}));
  doc["variables"] = json::array();
  EXPECT_TRUE(hasProblem(problems(), "/variables", {"must be an object"}));
}

TEST_F(SceneLoaderFixture, Dimension) {
  doc["dimension"] = 4;
  EXPECT_TRUE(hasProblem(problems(), "/dimension", {"'dimension' must be 2 or 3, not 4"}));
  doc["dimension"] = 2;
  bodies(R"([{"shape": {"type": "ShapeA", "radius": 0.5}, "material": "a", "pos": [1, 2], "vel": [3, 4]}])");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->scene.dimension, 2);
  EXPECT_EQ(sim->scene.bodies.pos[0], Vector3r(1, 2, 0));
  EXPECT_EQ(sim->scene.bodies.vel[0], Vector3r(3, 4, 0));
  // A 2D body moves in the xy plane and turns about z only.
  EXPECT_EQ(sim->scene.bodies.blockedDOFs[0], DOF_Z | DOF_RX | DOF_RY);
  EXPECT_EQ(sim->resolved["dimension"], 2);
}

TEST_F(SceneLoaderFixture, Seed) {
  doc["seed"] = -1;
  EXPECT_TRUE(hasProblem(problems(), "/seed", {"non-negative integer"}));
  doc["seed"] = 1.5;
  EXPECT_TRUE(hasProblem(problems(), "/seed", {"non-negative integer"}));
  doc["seed"] = 17;
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->scene.seed, 17u);
  EXPECT_EQ(sim->resolved["seed"], 17);
}

TEST_F(SceneLoaderFixture, MalformedStagesAndStartAreErrors) {
  doc["stages"] = json::array();
  doc["start"] = "checkpoint.json";
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/stages", {"non-empty array of stages"}));
  EXPECT_TRUE(hasProblem(ps, "/start", {"{\"checkpoint\": \"file.sdck\"}"}));
  EXPECT_TRUE(hasProblem(ps, "/run", {"either 'run' or 'stages'"}));
}

TEST_F(SceneLoaderFixture, PluginsMustBeAListOfNames) {
  doc["plugins"] = json::parse(R"(["dem-basic", 3])");
  EXPECT_TRUE(hasProblem(problems(), "/plugins/1", {"items of 'plugins' must be strings, not an integer"}));
  doc["plugins"] = "dem-basic";
  EXPECT_TRUE(hasProblem(problems(), "/plugins", {"'plugins' must be an array of strings"}));
  doc["plugins"] = json::parse(R"(["dem-basic"])");
  EXPECT_NE(load(), nullptr);
}

TEST_F(SceneLoaderFixture, MaterialsGetIndexAndDispatchType) {
  doc["materials"] =
      json::parse(R"([{"type": "MatC", "label": "c"}, {"type": "MatA"}, {"type": "MatB", "label": "b"}])");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  const auto& m = sim->scene.materials;
  ASSERT_EQ(m.size(), 3u);
  const auto names = kernel->registry().namesOfKind(Kind::Material);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m[static_cast<std::size_t>(i)]->index, i);
    const auto at = std::find(names.begin(), names.end(), m[static_cast<std::size_t>(i)]->typeName) - names.begin();
    EXPECT_EQ(m[static_cast<std::size_t>(i)]->materialType, at);
  }
  EXPECT_EQ(m[0]->typeName, "MatC");
  EXPECT_EQ(m[2]->label, "b");
}

TEST_F(SceneLoaderFixture, MaterialProblems) {
  doc["materials"] = json::parse(R"([{"type": "MatA", "label": "steel"}, {"type": "MatA", "label": "steel"},
                                     {"type": "MatZ"}, {"type": "MatA", "density": 0}])");
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/materials/1/label", {"material label 'steel' is used twice"}));
  EXPECT_TRUE(hasProblem(ps, "/materials/2/type", {"unknown Material type 'MatZ'"}));
  EXPECT_TRUE(hasProblem(ps, "/materials/3/density", {"'density' must be > 0, not 0"}));
  doc["materials"] = json::object();
  EXPECT_TRUE(hasProblem(problems(), "/materials", {"must be an array of materials, not an object"}));
}

TEST_F(SceneLoaderFixture, UnknownMaterialLabelWithDidYouMean) {
  doc["materials"] = json::parse(R"([{"type": "MatA", "label": "steel"}, {"type": "MatA", "label": "glass"}])");
  bodies(R"([{"shape": {"type": "ShapeA", "radius": 1}, "material": "steal", "pos": [0, 0, 0]}])");
  EXPECT_TRUE(hasProblem(problems(), "/bodies/0/material",
                         {"unknown material label 'steal'", "did you mean 'steel'?", "(labels: glass, steel)"}));
}

TEST_F(SceneLoaderFixture, MaterialByIndexOrTheLastOne) {
  doc["materials"] = json::parse(R"([{"type": "MatA", "label": "first"}, {"type": "MatA", "label": "last"}])");
  bodies(R"([{"shape": {"type": "ShapeA", "radius": 1}, "material": 0, "pos": [0, 0, 0]},
             {"shape": {"type": "ShapeA", "radius": 1}, "pos": [5, 0, 0]},
             {"shape": {"type": "ShapeA", "radius": 1}, "material": "first", "pos": [9, 0, 0]}])");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->scene.bodies.material, (std::vector<int>{0, 1, 0}));
  EXPECT_EQ(sim->scene.materialOf(1).label, "last");

  bodies(R"([{"shape": {"type": "ShapeA", "radius": 1}, "material": 2, "pos": [0, 0, 0]},
             {"shape": {"type": "ShapeA", "radius": 1}, "material": -1, "pos": [0, 0, 0]},
             {"shape": {"type": "ShapeA", "radius": 1}, "material": 1.5, "pos": [0, 0, 0]}])");
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/bodies/0/material", {"material index 2 is out of range (the scene has 2 materials)"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/1/material", {"material index -1 is out of range"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/2/material", {"must be a material label or index, not a number"}));
}

TEST_F(SceneLoaderFixture, BodyWithoutMaterialInASceneWithoutMaterials) {
  doc.erase("materials");
  bodies(R"([{"shape": {"type": "ShapeA", "radius": 1}, "pos": [0, 0, 0]}])");
  EXPECT_TRUE(hasProblem(problems(), "/bodies/0", {"no 'material'", "defines no materials"}));
}

TEST_F(SceneLoaderFixture, BodyProperties) {
  doc["materials"][0]["density"] = 2000;
  bodies(R"([{"shape": {"type": "ShapeA", "radius": 0.5}, "material": "a", "pos": [1, 2, 3], "vel": [4, 5, 6],
              "angVel": [7, 8, 9], "ori": [2, 0, 0, 0], "color": [1, 0, 0], "label": "ball"},
             {"shape": {"type": "ShapeB", "radius": 1}, "material": "a", "pos": [0, 0, -5], "ori": [1, 1, 1, 1]}])");
  fakes::addIg2(kernel->registry(), "Ig2_A_B", "ShapeA", "ShapeB");
  fakes::addIg2(kernel->registry(), "Ig2_B_B", "ShapeB", "ShapeB");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  const auto& b = sim->scene.bodies;
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b.pos[0], Vector3r(1, 2, 3));
  EXPECT_EQ(b.vel[0], Vector3r(4, 5, 6));
  EXPECT_EQ(b.angVel[0], Vector3r(7, 8, 9));
  EXPECT_EQ(b.color[0], Vector3r(1, 0, 0));
  EXPECT_EQ(b.label[0], "ball");
  EXPECT_EQ(b.ori[0].coeffs(), Quaternionr::Identity().coeffs());
  EXPECT_DOUBLE_EQ(b.ori[1].w(), 0.5);
  EXPECT_DOUBLE_EQ(b.ori[1].x(), 0.5);
  EXPECT_DOUBLE_EQ(b.ori[1].norm(), 1.0);
  // Mass properties from the shape and the material's density (fake: volume r^3).
  EXPECT_DOUBLE_EQ(b.mass[0], 2000 * 0.125);
  EXPECT_EQ(b.inertia[0], 250 * 0.25 * Vector3r(1, 2, 3));
  EXPECT_DOUBLE_EQ(b.mass[1], 2000.0);
  EXPECT_EQ(b.blockedDOFs[0], DOF_NONE);
  // Defaults.
  EXPECT_EQ(b.vel[1], Vector3r::Zero());
  EXPECT_EQ(b.color[1], Vector3r(0.5, 0.5, 0.5));
  EXPECT_EQ(b.label[1], "");
  // The dispatch index of a shape is its position among the registered shape names.
  const auto names = kernel->registry().namesOfKind(Kind::Shape);
  EXPECT_EQ(b.shapeType[0], std::find(names.begin(), names.end(), "ShapeA") - names.begin());
  EXPECT_EQ(b.shapeType[1], std::find(names.begin(), names.end(), "ShapeB") - names.begin());
  EXPECT_EQ(b.shape[0]->shapeType, b.shapeType[0]);
  EXPECT_EQ(b.shape[1]->typeName, "ShapeB");
}

TEST_F(SceneLoaderFixture, UnknownBodyKey) {
  bodies(R"([{"shape": {"type": "ShapeA", "radius": 0.5}, "material": "a", "pos": [0, 0, 0], "colour": [1, 0, 0]}])");
  EXPECT_TRUE(
      hasProblem(problems(), "/bodies/0/colour",
                 {"unknown body key 'colour'", "did you mean 'color'?",
                  "(valid: shape, material, pos, ori, vel, angVel, fixed, blockedDOFs, color, label, mass, inertia)"}));
}

TEST_F(SceneLoaderFixture, MissingBodyKeys) {
  bodies(R"([{"shape": {"type": "ShapeA", "radius": 0.5}, "material": "a"},
             {"material": "a", "pos": [0, 0, 0]},
             {"shape": {"type": "ShapeA"}, "material": "a", "pos": [0, 0, 0]},
             "ball"])");
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/bodies/0", {"missing required key 'pos'"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/1", {"missing required key 'shape'", "ShapeA"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/2/shape", {"missing required parameter 'radius'"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/3", {"a body must be an object", "not a string"}));
  doc["bodies"] = json::object();
  EXPECT_TRUE(hasProblem(problems(), "/bodies", {"'bodies' must be an array"}));
}

TEST_F(SceneLoaderFixture, BadBodyValues) {
  bodies(R"([{"shape": {"type": "ShapeA", "radius": 0.5}, "material": "a", "pos": [0, 0],
              "ori": [0, 0, 0, 0], "vel": "fast", "label": 3, "fixed": "yes"}])");
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/bodies/0/pos", {"'pos' must be an array of 3 numbers, not an array of 2"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/0/ori", {"zero quaternion"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/0/vel", {"'vel' must be an array of 3 numbers, not a string"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/0/label", {"'label' must be a string, not an integer"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/0/fixed", {"'fixed' must be true or false, not a string"}));
}

TEST_F(SceneLoaderFixture, BlockedDofs) {
  bodies(R"([{"shape": {"type": "ShapeA", "radius": 0.5}, "material": "a", "pos": [0, 0, 0], "blockedDOFs": "xzY"},
             {"shape": {"type": "ShapeA", "radius": 0.5}, "material": "a", "pos": [5, 0, 0], "blockedDOFs": "xyzXYZ"},
             {"shape": {"type": "ShapeA", "radius": 0.5}, "material": "a", "pos": [9, 0, 0], "blockedDOFs": ""}])");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->scene.bodies.blockedDOFs[0], DOF_X | DOF_Z | DOF_RY);
  EXPECT_EQ(sim->scene.bodies.blockedDOFs[1], DOF_ALL);
  EXPECT_TRUE(sim->scene.bodies.isFixed(1));
  EXPECT_EQ(sim->scene.bodies.blockedDOFs[2], DOF_NONE);

  bodies(R"([{"shape": {"type": "ShapeA", "radius": 0.5}, "material": "a", "pos": [0, 0, 0], "blockedDOFs": "xq"},
             {"shape": {"type": "ShapeA", "radius": 0.5}, "material": "a", "pos": [0, 0, 0], "blockedDOFs": 3}])");
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/bodies/0/blockedDOFs", {"the letter 'q'", "x, y, z", "X, Y, Z"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/1/blockedDOFs", {"must be a string of the letters xyzXYZ, not an integer"}));
}

TEST_F(SceneLoaderFixture, FixedBodies) {
  bodies(R"([{"shape": {"type": "ShapeA", "radius": 0.5}, "material": "a", "pos": [0, 0, 0], "fixed": true},
             {"shape": {"type": "FakeWall"}, "material": "a", "pos": [0, 0, -1]},
             {"shape": {"type": "ShapeA", "radius": 0.5}, "material": "a", "pos": [3, 0, 0], "fixed": false,
              "blockedDOFs": "z"},
             {"shape": {"type": "ShapeA", "radius": 0.5}, "material": "a", "pos": [6, 0, 0]}])");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  const auto& b = sim->scene.bodies;
  EXPECT_EQ(b.blockedDOFs[0], DOF_ALL);
  EXPECT_EQ(b.blockedDOFs[1], DOF_ALL) << "a wall is fixed by default";
  EXPECT_EQ(b.blockedDOFs[2], DOF_Z);
  EXPECT_EQ(sim->movableBodies(), 2u);
}

TEST_F(SceneLoaderFixture, UnfixedMasslessBodyIsAnError) {
  bodies(R"([{"shape": {"type": "FakeWall"}, "material": "a", "pos": [0, 0, 0], "fixed": false}])");
  EXPECT_TRUE(hasProblem(problems(), "/bodies/0", {"not fixed but has no mass"}));
}

TEST_F(SceneLoaderFixture, RandomOrientationIsAUnitQuaternionReproducibleFromTheSeed) {
  bodies(
      R"js([{"shape": {"type": "ShapeA", "radius": 0.5}, "material": "a", "pos": [0, 0, 0], "ori": "randomOrientation()"},
             {"shape": {"type": "ShapeA", "radius": 0.5}, "material": "a", "pos": [5, 0, 0], "ori": " randomOrientation( ) "}])js");
  doc["seed"] = 11;
  auto s1 = load();
  auto s2 = load();
  doc["seed"] = 12;
  auto s3 = load();
  ASSERT_TRUE(s1 && s2 && s3);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(s1->scene.bodies.ori[i].norm(), 1.0, 1e-15);
    EXPECT_EQ(s1->scene.bodies.ori[i].coeffs(), s2->scene.bodies.ori[i].coeffs());
    EXPECT_NE(s1->scene.bodies.ori[i].coeffs(), s3->scene.bodies.ori[i].coeffs());
  }
  EXPECT_NE(s1->scene.bodies.ori[0].coeffs(), s1->scene.bodies.ori[1].coeffs());
}

TEST_F(SceneLoaderFixture, GeneratorEmitsBodiesFromTheTemplate) {
  doc["seed"] = 5;
  doc["variables"] = json::parse(R"({"R": 0.25})");
  bodies(R"js([{"generate": "FakeLine", "n": 4, "spacing": 2,
              "body": {"shape": {"type": "ShapeA", "radius": "R*(i+1)"}, "material": "a",
                       "pos": [0, "i", "uniform(0, 1)"]}},
             {"shape": {"type": "ShapeA", "radius": 1}, "material": "a", "pos": [0, 0, -10]}])js");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  const auto& b = sim->scene.bodies;
  ASSERT_EQ(b.size(), 5u);
  for (std::size_t i = 0; i < 4; ++i) {
    const double di = static_cast<double>(i);
    EXPECT_EQ(b.pos[i].x(), 2 * di) << i;  // the generator's offset
    EXPECT_EQ(b.pos[i].y(), di) << i;      // the template's expression in i
    EXPECT_GE(b.pos[i].z(), 0.0);
    EXPECT_LT(b.pos[i].z(), 1.0);
    EXPECT_DOUBLE_EQ(std::static_pointer_cast<fakes::FakeBall>(b.shape[i])->radius, 0.25 * (di + 1));
  }
  EXPECT_EQ(b.pos[4], Vector3r(0, 0, -10));
  // The draws are reproducible from the seed and change with it.
  auto again = load();
  ASSERT_NE(again, nullptr);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(again->scene.bodies.pos[i].z(), b.pos[i].z());
  doc["seed"] = 6;
  auto other = load();
  ASSERT_NE(other, nullptr);
  int same = 0;
  for (std::size_t i = 0; i < 4; ++i) same += other->scene.bodies.pos[i].z() == b.pos[i].z() ? 1 : 0;
  EXPECT_LT(same, 4);
}

TEST_F(SceneLoaderFixture, GeneratorMayRetractBodies) {
  bodies(R"([{"generate": "FakeLine", "n": 5, "retractOdd": true,
              "body": {"shape": {"type": "ShapeA", "radius": 0.1}, "material": "a", "label": "b"}}])");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  const auto& b = sim->scene.bodies;
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b.pos[0].x(), 0.0);
  EXPECT_EQ(b.pos[1].x(), 2.0);
  EXPECT_EQ(b.pos[2].x(), 4.0);
  // Every array of the body store shrank together.
  EXPECT_EQ(b.shape.size(), 3u);
  EXPECT_EQ(b.mass.size(), 3u);
  EXPECT_EQ(b.label.size(), 3u);
  EXPECT_EQ(b.shapeType.size(), 3u);
}

TEST_F(SceneLoaderFixture, GeneratorProblems) {
  bodies(R"([{"generate": "FakeLin", "body": {"shape": {"type": "ShapeA", "radius": 0.1}}},
             {"generate": "FakeLine", "n": 2},
             {"generate": "FakeLine", "m": 2, "body": {"shape": {"type": "ShapeA", "radius": 0.1}}},
             {"generate": "FakeLine", "body": {"shape": {"type": "ShapeA", "radius": 0.1}, "colour": 1}},
             {"generate": "ShapeA", "body": {"shape": {"type": "ShapeA", "radius": 0.1}}}])");
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/bodies/0/generate", {"unknown Generator type 'FakeLin'", "did you mean 'FakeLine'?"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/1", {"needs a 'body' template"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/2/m", {"unknown parameter 'm' of FakeLine", "did you mean 'n'?"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/3/body/colour", {"unknown body key 'colour'"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/4/generate", {"'ShapeA' is a Shape", "a Generator is expected"}));
}

TEST_F(SceneLoaderFixture, RunLength) {
  doc["run"] = json::parse(R"({"iterations": "2*5"})");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->limit.iterations, 10);
  EXPECT_LT(sim->limit.time, 0);
  doc["run"] = json::parse(R"({"time": 0.5})");
  sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->limit.time, 0.5);
  EXPECT_LT(sim->limit.iterations, 0);
}

TEST_F(SceneLoaderFixture, RunProblems) {
  doc["run"] = json::parse(R"({"iterations": 10, "time": 1})");
  EXPECT_TRUE(hasProblem(problems(), "/run/iterations",
                         {"either 'iterations' or 'time', not both", "{\"iterations\": N} or {\"time\": T}"}));
  doc["run"] = json::parse(R"({"steps": 10})");
  EXPECT_TRUE(hasProblem(problems(), "/run", {"{\"iterations\": N} or {\"time\": T}"}));
  doc["run"] = 10;
  EXPECT_TRUE(hasProblem(problems(), "/run", {"{\"iterations\": N} or {\"time\": T}"}));
  doc["run"] = json::parse(R"({"iterations": -1})");
  EXPECT_TRUE(hasProblem(problems(), "/run/iterations", {"'iterations' must be >= 0"}));
  doc["run"] = json::parse(R"({"iterations": 2.5})");
  EXPECT_TRUE(hasProblem(problems(), "/run/iterations", {"whole number"}));
  doc["run"] = json::parse(R"({"time": -1})");
  EXPECT_TRUE(hasProblem(problems(), "/run/time", {"'time' must be >= 0"}));
  doc.erase("run");
  EXPECT_TRUE(hasProblem(problems(), "", {"missing key 'run'"}));
}

TEST_F(SceneLoaderFixture, EngineLabelsMustBeUnique) {
  doc["engines"] =
      json::parse(R"([{"type": "CountingEngine", "label": "count"}, {"type": "FakeResetter", "label": "reset"},
                                   {"type": "CountingEngine", "label": "count"}, {"type": "CountingEngine"},
                                   {"type": "CountingEngine"}])");
  const auto ps = problems();
  EXPECT_EQ(ps.size(), 1u) << listProblems(ps);  // unlabelled engines do not clash
  EXPECT_TRUE(hasProblem(ps, "/engines/2/label", {"engine label 'count' is used twice"}));
}

TEST_F(SceneLoaderFixture, EnginesAreBuiltInOrderAndFindableByLabel) {
  doc["engines"] = json::parse(R"([{"type": "FakeResetter"}, {"type": "CountingEngine", "label": "count"},
                                   "FakeCollider"])");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  ASSERT_EQ(sim->scene.engines.size(), 3u);
  EXPECT_EQ(sim->scene.engines[0]->typeName, "FakeResetter");
  EXPECT_EQ(sim->scene.engines[2]->typeName, "FakeCollider");
  EXPECT_EQ(sim->scene.findEngine("count"), sim->scene.engines[1].get());
  EXPECT_EQ(sim->scene.findEngine("nope"), nullptr);
  EXPECT_EQ(sim->resolved["engines"][2]["verletDist"], 0.05);
}

TEST_F(SceneLoaderFixture, UnknownEngineParameterPointsIntoTheEngineList) {
  doc["engines"] = json::parse(R"([{"type": "FakeResetter"}, {"type": "CountingEngine"},
                                   {"type": "FakeCollider", "verletDis": 0.01}])");
  EXPECT_TRUE(hasProblem(problems(), "/engines/2/verletDis",
                         {"did you mean 'verletDist'?", "(valid: label, dead, verletDist, bounders)"}));
  doc["engines"] = json::object();
  EXPECT_TRUE(hasProblem(problems(), "/engines", {"'engines' must be an array"}));
}

TEST(SceneParse, SyntaxErrorGivesLineAndColumn) {
  const std::string text = "{\n  \"dt\": 1,\n  \"x\": ]\n}\n";
  try {
    SceneLoader::parse(text, "bad.json");
    FAIL() << "invalid JSON must be refused";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    const Problem& p = e.problems()[0];
    // The ']' is the 8th character of line 3.
    EXPECT_EQ(p.file, "bad.json:3:8");
    EXPECT_TRUE(contains(p.message, "invalid JSON at line 3, column 8")) << p.message;
    EXPECT_FALSE(contains(p.message, "[json.exception")) << "the library's prefix is noise: " << p.message;
  }
}

TEST(SceneParse, TruncatedDocumentGivesLineAndColumn) {
  const std::string text = "{\n  \"sudodem\": 1,\n  \"dt\": [1, 2";
  try {
    SceneLoader::parse(text, "cut.json");
    FAIL() << "truncated JSON must be refused";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    const Problem& p = e.problems()[0];
    EXPECT_TRUE(contains(p.file, "cut.json:3:")) << p.file;
    EXPECT_TRUE(contains(p.message, "invalid JSON at line 3, column ")) << p.message;
  }
}

TEST(SceneParse, ErrorOnTheFirstLine) {
  try {
    SceneLoader::parse("[1, 2,, 3]", "first.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems()[0].file, "first.json:1:7");
  }
}

TEST(SceneParse, ValidText) {
  const auto j = SceneLoader::parse(R"({"sudodem": 1})", "ok.json");
  EXPECT_EQ(j["sudodem"], 1);
}

TEST(SceneReadFile, MissingFile) {
  const auto dir = test::freshTempDir("unit-readfile");
  const auto missing = dir / "nothing.json";
  try {
    SceneLoader::readFile(missing);
    FAIL() << "a missing file must be an InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].file, missing.string());
    EXPECT_TRUE(contains(e.problems()[0].message, "no such scene file"));
  }
  try {
    SceneLoader::readFile(dir);
    FAIL() << "a directory must be an InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "is a directory")) << e.what();
  }
  {
    std::ofstream out(dir / "s.json");
    out << "{\"sudodem\": 1,\n \"dt\": }";
  }
  try {
    SceneLoader::readFile(dir / "s.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems()[0].file, (dir / "s.json").string() + ":2:8");
  }
  {
    std::ofstream out(dir / "good.json");
    out << R"({"sudodem": 1, "dt": 0.5})";
  }
  EXPECT_EQ(SceneLoader::readFile(dir / "good.json")["dt"], 0.5);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sudodem

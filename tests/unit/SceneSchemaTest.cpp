// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "Fakes.hpp"
#include "sudodem/kernel/ComponentFactory.hpp"
#include "sudodem/kernel/JsonSchemaExport.hpp"
#include "sudodem/kernel/SceneSchema.hpp"

namespace sudodem {
namespace {

using fakes::hasProblem;
using nlohmann::json;

std::set<std::string> keysOf(const json& o) {
  std::set<std::string> s;
  for (auto it = o.begin(); it != o.end(); ++it) s.insert(it.key());
  return s;
}

// --schema and the loader describe scene objects from the same declaration: every key the
// loader knows is exported, nothing else is, and the same keys are required.
TEST(SceneSchema, ExportHasExactlyTheDeclaredKeys) {
  Registry reg;
  const json schema = sceneJsonSchema(reg);
  for (const SceneSchema* o : SceneSchema::all()) {
    const json& def = schema.at("$defs").at("scene." + o->name);
    const auto keys = o->keys();
    EXPECT_EQ(keysOf(def.at("properties")), std::set<std::string>(keys.begin(), keys.end())) << o->name;
    std::set<std::string> required;
    for (const auto& p : o->schema.params()) {
      if (p.required) required.insert(p.name);
    }
    std::set<std::string> exported;
    if (def.contains("required")) {
      for (const auto& r : def["required"]) exported.insert(r.get<std::string>());
    }
    EXPECT_EQ(exported, required) << o->name;
    EXPECT_EQ(def.at("additionalProperties"), false) << o->name;
  }
  EXPECT_EQ(keysOf(schema.at("properties")), keysOf(schema.at("$defs").at("scene.scene").at("properties")));
  EXPECT_TRUE(schema.contains("oneOf"));  // run or stages
}

TEST(SceneSchema, TopLevelKeysOfTheFormat) {
  const auto keys = SceneSchema::scene().keys();
  for (const char* k : {"sudodem", "description", "dimension", "seed", "variables", "plugins", "dt", "materials",
                        "bodies", "engines", "run", "stages", "start"}) {
    EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
  }
}

struct ValidateObject : ::testing::Test {
  std::unique_ptr<Kernel> kernel = fakes::fakeKernel();
  Diagnostics diag{"scene.json"};
  Expression expr;
  ComponentFactory factory{kernel->registry(), diag, expr};
};

TEST_F(ValidateObject, UnknownKeysAreNamedWithTheNearestOnes) {
  EXPECT_FALSE(factory.validateObject(SceneSchema::stage(), json::parse(R"({"untill": {"time": 1}})"), "/stages/0"));
  EXPECT_TRUE(hasProblem(diag.problems(), "/stages/0/untill",
                         {"unknown stage key 'untill'; did you mean 'until'? (valid: label, description"}));
  EXPECT_TRUE(hasProblem(diag.problems(), "/stages/0", {"missing required key 'until'"}));
}

TEST_F(ValidateObject, NestedObjectsAreValidatedWithTheirOwnSchema) {
  EXPECT_FALSE(factory.validateObject(SceneSchema::stage(), json::parse(R"({"until": {"evnt": "a.b"}})"), "/s"));
  EXPECT_TRUE(hasProblem(diag.problems(), "/s/until/evnt", {"unknown 'until' condition 'evnt'", "'event'"}));
  EXPECT_FALSE(factory.validateObject(SceneSchema::stage(), json::parse(R"({"until": {}})"), "/t"));
  EXPECT_TRUE(hasProblem(diag.problems(), "/t/until", {"'until' needs at least one of"}));
  EXPECT_FALSE(factory.validateObject(SceneSchema::stage(), json::parse(R"({"until": 3})"), "/u"));
  EXPECT_TRUE(hasProblem(diag.problems(), "/u/until", {"'until' must be an object with", "not an integer"}));
}

TEST_F(ValidateObject, TypesRangesAndExpressionsAreThoseOfComponentParameters) {
  expr.setVariable("n", 4);
  auto ok = factory.validateObject(SceneSchema::run(), json::parse(R"({"iterations": "2*n"})"), "/run");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->values()["iterations"], 8);
  EXPECT_TRUE(ok->values()["time"].is_null());
  EXPECT_FALSE(factory.validateObject(SceneSchema::run(), json::parse(R"({"time": -1})"), "/run"));
  EXPECT_TRUE(hasProblem(diag.problems(), "/run/time", {"'time' must be >= 0, not -1"}));
  EXPECT_FALSE(factory.validateObject(SceneSchema::run(), json::parse(R"({"iterations": 1, "time": 1})"), "/r"));
  EXPECT_TRUE(hasProblem(diag.problems(), "/r/iterations", {"either 'iterations' or 'time', not both"}));
  EXPECT_FALSE(factory.validateObject(SceneSchema::run(), json::object(), "/q"));
  EXPECT_TRUE(hasProblem(diag.problems(), "/q", {"missing key 'iterations' or 'time'"}));
}

TEST_F(ValidateObject, BodiesBuildTheirShapeAndFillDefaults) {
  auto b = factory.validateObject(SceneSchema::body(),
                                  json::parse(R"({"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [1, 2, 3]})"),
                                  "/bodies/0");
  ASSERT_TRUE(b) << fakes::listProblems(diag.problems());
  EXPECT_EQ(b->components("shape").size(), 1u);
  EXPECT_EQ(b->values()["pos"], json::parse("[1.0, 2.0, 3.0]"));
  EXPECT_EQ(b->values()["vel"], json::parse("[0.0, 0.0, 0.0]"));
  EXPECT_TRUE(b->values()["fixed"].is_null());  // the shape decides
  EXPECT_FALSE(factory.validateObject(SceneSchema::body(), json::parse(R"({"pos": "up"})"), "/bodies/1"));
  EXPECT_TRUE(hasProblem(diag.problems(), "/bodies/1/pos", {"'pos' must be an array of 3 numbers, not a string"}));
  EXPECT_TRUE(hasProblem(diag.problems(), "/bodies/1", {"missing required key 'shape'", "registered: ", "ShapeA"}));
  // A template needs no position: the generator places it.
  EXPECT_TRUE(factory.validateObject(SceneSchema::bodyTemplate(),
                                     json::parse(R"({"shape": {"type": "ShapeA", "radius": 0.5}})"), "/t"));
}

TEST_F(ValidateObject, ChecksReplaceTheValueCheckOfTheirKey) {
  std::map<std::string, ComponentFactory::Check> checks;
  checks["seed"] = [](const json& v, const std::string&) -> std::optional<json> { return v.get<int>() + 1; };
  auto top = factory.validateObject(SceneSchema::scene(), json::parse(R"({"sudodem": 1, "dt": 1, "seed": 4,
                                    "run": {"iterations": 1}})"),
                                    "", checks, {"run"});
  ASSERT_TRUE(top) << fakes::listProblems(diag.problems());
  EXPECT_EQ(top->values()["seed"], 5);
  EXPECT_FALSE(top->values().contains("run"));  // deferred
}

}  // namespace
}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "Fakes.hpp"
#include "sudodem/kernel/ComponentFactory.hpp"

namespace sudodem {
namespace {

using fakes::contains;
using fakes::hasProblem;
using nlohmann::json;

/// A factory over the fake registry, with its own diagnostics and expression evaluator.
struct FactoryFixture : ::testing::Test {
  std::unique_ptr<Kernel> kernel = fakes::fakeKernel();
  Diagnostics diag{"f.json"};
  Expression expr;
  ComponentFactory factory{kernel->registry(), diag, expr, 3};

  std::shared_ptr<fakes::FakeEngine> buildEngine(json spec, json* filled = nullptr) {
    if (!spec.contains("size")) spec["size"] = 1.0;
    spec["type"] = "FakeEngine";
    return std::dynamic_pointer_cast<fakes::FakeEngine>(factory.build(Kind::Engine, spec, "/engines/0", filled));
  }
  const std::vector<Problem>& problems() const { return diag.problems(); }
};

TEST_F(FactoryFixture, DefaultsAreFilledIn) {
  json filled;
  auto e = buildEngine(json::object(), &filled);
  ASSERT_NE(e, nullptr) << fakes::listProblems(problems());
  EXPECT_TRUE(diag.ok());
  EXPECT_EQ(e->typeName, "FakeEngine");
  const Params& p = e->params;
  EXPECT_EQ(p.real("gain"), 0.5);
  EXPECT_EQ(p.integer("count"), 3);
  EXPECT_EQ(p.string("mode"), "fast");
  EXPECT_TRUE(p.boolean("on"));
  EXPECT_FALSE(p.boolean("dead"));
  EXPECT_EQ(p.string("label"), "");
  EXPECT_EQ(p.vector3("gravity"), Vector3r(0, 0, -9.81));
  EXPECT_EQ(p.vector2("offset"), Vector2r(1, 2));
  EXPECT_EQ(p.quaternion("ori").coeffs(), Quaternionr::Identity().coeffs());
  EXPECT_TRUE(p.strings("tags").empty());
  EXPECT_TRUE(p.json("extra").is_null());
  EXPECT_EQ(p.real("size"), 1.0);
  // The filled specification has every key of the schema and the type.
  EXPECT_EQ(filled["type"], "FakeEngine");
  for (const auto& spec : fakes::deref(kernel->registry().find("FakeEngine")).schema.params()) {
    EXPECT_TRUE(filled.contains(spec.name)) << spec.name;
  }
  EXPECT_EQ(filled["count"], 3);
  EXPECT_EQ(filled["gravity"], json::parse("[0, 0, -9.81]"));
  // Built components are remembered by kind.
  ASSERT_EQ(factory.builtOfKind(Kind::Engine).size(), 1u);
  EXPECT_EQ(factory.builtOfKind(Kind::Engine)[0].get(), e.get());
  EXPECT_TRUE(factory.builtOfKind(Kind::Shape).empty());
}

TEST_F(FactoryFixture, GivenValuesOverrideDefaults) {
  auto e = buildEngine(json::parse(R"({"gain": 0.25, "count": 7, "mode": "slow", "on": false, "label": "x",
                                        "gravity": [1, 2, 3], "tags": ["a", "b"], "extra": {"k": 1}, "dead": true})"));
  ASSERT_NE(e, nullptr) << fakes::listProblems(problems());
  EXPECT_EQ(e->params.real("gain"), 0.25);
  EXPECT_EQ(e->params.integer("count"), 7);
  EXPECT_EQ(e->params.string("mode"), "slow");
  EXPECT_FALSE(e->params.boolean("on"));
  EXPECT_EQ(e->label, "x");
  EXPECT_TRUE(e->dead);
  EXPECT_EQ(e->params.vector3("gravity"), Vector3r(1, 2, 3));
  EXPECT_EQ(e->params.strings("tags"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(e->params.json("extra")["k"], 1);
}

TEST_F(FactoryFixture, TypeNameAloneIsAComponent) {
  auto c = factory.build(Kind::Engine, json("CountingEngine"), "/engines/3");
  ASSERT_NE(c, nullptr) << fakes::listProblems(problems());
  EXPECT_EQ(c->typeName, "CountingEngine");
}

TEST_F(FactoryFixture, RequiredParameterMissing) {
  auto c = factory.build(Kind::Shape, json::parse(R"({"type": "ShapeA"})"), "/bodies/4/shape");
  EXPECT_EQ(c, nullptr);
  EXPECT_TRUE(hasProblem(problems(), "/bodies/4/shape", {"missing required parameter 'radius'", "ShapeA"}));
  EXPECT_TRUE(factory.builtOfKind(Kind::Shape).empty());
}

TEST_F(FactoryFixture, UnknownKeyNamesTheNearestKeyTheValidKeysAndThePointer) {
  auto c = factory.build(Kind::Engine, json::parse(R"({"type": "FakeCollider", "verletDis": 0.1})"), "/engines/2");
  EXPECT_EQ(c, nullptr);
  EXPECT_TRUE(hasProblem(problems(), "/engines/2/verletDis",
                         {"unknown parameter 'verletDis' of FakeCollider", "did you mean 'verletDist'?",
                          "(valid: label, dead, verletDist, bounders)"}));
}

TEST_F(FactoryFixture, KeysWithSlashesAreEscapedInThePointer) {
  factory.build(Kind::Engine, json::parse(R"({"type": "FakeCollider", "a/b": 1})"), "/engines/0");
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/a~1b", {"unknown parameter 'a/b'"}));
}

TEST_F(FactoryFixture, EveryProblemOfOneComponentIsReported) {
  auto e = buildEngine(json::parse(R"({"gian": 0.1, "count": 0, "mode": "fsat", "on": "yes"})"));
  EXPECT_EQ(e, nullptr);
  EXPECT_EQ(problems().size(), 4u) << fakes::listProblems(problems());
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/gian", {"did you mean 'gain'?"}));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/count", {"'count' must be >= 1, not 0"}));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/mode", {"must be one of fast, slow, careful", "not 'fsat'"}));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/on", {"must be true or false, not a string"}));
}

TEST_F(FactoryFixture, WrongJsonTypes) {
  buildEngine(json::parse(R"({"gain": true})"));
  EXPECT_TRUE(
      hasProblem(problems(), "/engines/0/gain", {"'gain' must be a number or an expression string, not a boolean"}));
  buildEngine(json::parse(R"({"gain": [0.5]})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/gain", {"not an array"}));
  buildEngine(json::parse(R"({"count": true})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/count", {"'count' must be an integer, not a boolean"}));
  buildEngine(json::parse(R"({"count": 2.5})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/count", {"must be a whole number, not 2.5"}));
  buildEngine(json::parse(R"({"on": 1})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/on", {"must be true or false, not an integer"}));
  buildEngine(json::parse(R"({"mode": 3})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/mode", {"'mode' must be a string, not an integer"}));
  buildEngine(json::parse(R"({"gravity": {"x": 1}})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/gravity", {"must be an array of 3 numbers, not an object"}));
  buildEngine(json::parse(R"({"gravity": [1, "two", 3]})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/gravity/1", {"unknown name 'two'"}));
  buildEngine(json::parse(R"({"gravity": [1, null, 3]})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/gravity/1", {"'gravity'[1] must be a number", "not null"}));
  buildEngine(json::parse(R"({"tags": "a"})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/tags", {"must be an array of strings, not a string"}));
  buildEngine(json::parse(R"({"tags": ["a", 2]})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/tags/1", {"items of 'tags' must be strings, not an integer"}));
}

TEST_F(FactoryFixture, WholeFloatIsAnInteger) {
  auto e = buildEngine(json::parse(R"({"count": 4.0})"));
  ASSERT_NE(e, nullptr) << fakes::listProblems(problems());
  EXPECT_EQ(e->params.integer("count"), 4);
}

TEST_F(FactoryFixture, RangeViolations) {
  // Inclusive bounds accept the bound itself.
  EXPECT_NE(buildEngine(json::parse(R"({"gain": 0})")), nullptr);
  EXPECT_NE(buildEngine(json::parse(R"({"gain": 1})")), nullptr);
  EXPECT_NE(buildEngine(json::parse(R"({"cap": 10})")), nullptr);
  EXPECT_TRUE(diag.ok()) << fakes::listProblems(problems());

  buildEngine(json::parse(R"({"gain": -0.1})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/gain", {"'gain' must be >= 0, not -0.1"}));
  buildEngine(json::parse(R"({"gain": 1.5})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/gain", {"'gain' must be <= 1, not 1.5"}));
  buildEngine(json::parse(R"({"stiff": 0})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/stiff", {"'stiff' must be > 0, not 0"}));
  buildEngine(json::parse(R"({"stiff": -3})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/stiff", {"'stiff' must be > 0, not -3"}));
  buildEngine(json::parse(R"({"cap": 10.5})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/cap", {"'cap' must be <= 10, not 10.5"}));
  buildEngine(json::parse(R"({"count": "0"})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/count", {"'count' must be >= 1, not 0"}));
  // A value computed by an expression is checked too.
  buildEngine(json::parse(R"({"gain": "2*0.75"})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/gain", {"must be <= 1, not 1.5"}));
  EXPECT_EQ(problems().size(), 7u) << fakes::listProblems(problems());
}

TEST_F(FactoryFixture, StringChoices) {
  auto e = buildEngine(json::parse(R"({"mode": "careful"})"));
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->params.string("mode"), "careful");
  buildEngine(json::parse(R"({"mode": "slwo"})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/mode",
                         {"'mode' must be one of fast, slow, careful, not 'slwo'; did you mean 'slow'?"}));
  buildEngine(json::parse(R"({"mode": "sideways"})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/mode", {"must be one of fast, slow, careful, not 'sideways'"}));
}

TEST_F(FactoryFixture, Vector3IsPaddedWithZeroIn2D) {
  factory.setDimension(2);
  auto e = buildEngine(json::parse(R"({"gravity": [0, -9.81]})"));
  ASSERT_NE(e, nullptr) << fakes::listProblems(problems());
  EXPECT_EQ(e->params.vector3("gravity"), Vector3r(0, -9.81, 0));
  // Three components are fine in 2D too.
  auto e3 = buildEngine(json::parse(R"({"gravity": [1, 2, 3]})"));
  ASSERT_NE(e3, nullptr);
  EXPECT_EQ(e3->params.vector3("gravity"), Vector3r(1, 2, 3));
}

TEST_F(FactoryFixture, Vector3IsNotPaddedIn3D) {
  buildEngine(json::parse(R"({"gravity": [0, -9.81]})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/gravity", {"must be an array of 3 numbers, not an array of 2"}));
  buildEngine(json::parse(R"({"offset": [1, 2, 3]})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/offset", {"must be an array of 2 numbers, not an array of 3"}));
}

TEST_F(FactoryFixture, QuaternionIsNormalised) {
  auto e = buildEngine(json::parse(R"({"ori": [0, 0, 0, 2]})"));
  ASSERT_NE(e, nullptr) << fakes::listProblems(problems());
  const Quaternionr q = e->params.quaternion("ori");
  EXPECT_DOUBLE_EQ(q.w(), 0.0);
  EXPECT_DOUBLE_EQ(q.z(), 1.0);
  auto e2 = buildEngine(json::parse(R"({"ori": [1, 1, 1, 1]})"));
  ASSERT_NE(e2, nullptr);
  const Quaternionr q2 = e2->params.quaternion("ori");
  EXPECT_DOUBLE_EQ(q2.w(), 0.5);
  EXPECT_DOUBLE_EQ(q2.x(), 0.5);
  EXPECT_DOUBLE_EQ(q2.y(), 0.5);
  EXPECT_DOUBLE_EQ(q2.z(), 0.5);
  EXPECT_DOUBLE_EQ(q2.norm(), 1.0);
  buildEngine(json::parse(R"({"ori": [0, 0, 0, 0]})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/ori", {"zero quaternion"}));
  buildEngine(json::parse(R"({"ori": [1, 0, 0]})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/ori", {"array of 4 numbers"}));
}

TEST_F(FactoryFixture, ExpressionsInNumbers) {
  expr.setVariable("R", 0.125);
  auto e = buildEngine(json::parse(R"js({"gain": "atan(0.3)", "cap": "2*R*4 - R", "count": "2*3",
                                        "gravity": ["0", "R", "-9.81*2"], "size": "pi"})js"));
  ASSERT_NE(e, nullptr) << fakes::listProblems(problems());
  EXPECT_DOUBLE_EQ(e->params.real("gain"), std::atan(0.3));
  EXPECT_DOUBLE_EQ(e->params.real("cap"), 0.875);
  EXPECT_EQ(e->params.integer("count"), 6);
  EXPECT_EQ(e->params.vector3("gravity"), Vector3r(0, 0.125, -19.62));
  EXPECT_DOUBLE_EQ(e->params.real("size"), std::numbers::pi);
  // The numbers are stored as numbers, not as the expression strings.
  EXPECT_TRUE(e->params.values()["gain"].is_number());
}

TEST_F(FactoryFixture, ExpressionErrorsCarryThePointer) {
  buildEngine(json::parse(R"({"cap": "2*Rr"})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/cap", {"unknown name 'Rr'"}));
  buildEngine(json::parse(R"({"count": "7/2"})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/count", {"must be a whole number, not 3.5"}));
}

TEST_F(FactoryFixture, NonFiniteResultsAreRefused) {
  buildEngine(json::parse(R"({"cap": "1/0"})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/cap", {"'cap' is not a finite number (inf)"}));
  buildEngine(json::parse(R"js({"size": "sqrt(-1)"})js"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/size", {"'size' is not a finite number (NaN)"}));
  buildEngine(json::parse(R"js({"cap": "ln(0)"})js"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/cap", {"not a finite number"}));
  buildEngine(json::parse(R"({"gravity": [0, 0, "1/0"]})"));
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/gravity/2", {"not a finite number"}));
  EXPECT_EQ(factory.number(json("10^400"), "/x", "'x'"), std::nullopt);
  EXPECT_TRUE(hasProblem(problems(), "/x", {"not a finite number"}));
}

TEST_F(FactoryFixture, NumberHelpers) {
  EXPECT_EQ(factory.number(json(2.5), "/a", "'a'"), 2.5);
  EXPECT_EQ(factory.number(json("1+1"), "/a", "'a'"), 2.0);
  EXPECT_EQ(factory.integer(json(12), "/b", "'b'"), 12);
  EXPECT_EQ(factory.integer(json("3*4"), "/b", "'b'"), 12);
  const auto v = factory.numbers(json::parse(R"([1, "2", 3.5])"), "/c", 3, "'c'");
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(*v, (std::vector<double>{1, 2, 3.5}));
  EXPECT_TRUE(diag.ok()) << fakes::listProblems(problems());
  EXPECT_EQ(factory.number(json(true), "/d", "'d'"), std::nullopt);
  EXPECT_TRUE(hasProblem(problems(), "/d", {"'d' must be a number or an expression string, not a boolean"}));
}

TEST_F(FactoryFixture, UnknownTypeNameWithDidYouMean) {
  auto c = factory.build(Kind::Engine, json::parse(R"({"type": "CountingEngien"})"), "/engines/1");
  EXPECT_EQ(c, nullptr);
  EXPECT_TRUE(hasProblem(problems(), "/engines/1/type",
                         {"unknown Engine type 'CountingEngien'", "did you mean 'CountingEngine'?",
                          "registered: ", "FakeCollider", "InteractionLoop"}));
}

TEST_F(FactoryFixture, UnknownTypeWhenNoneOfTheKindIsRegistered) {
  Kernel bare;
  ComponentFactory f(bare.registry(), diag, expr);
  f.build(Kind::Shape, json("Sphere"), "/bodies/0/shape");
  EXPECT_TRUE(
      hasProblem(problems(), "/bodies/0/shape/type", {"unknown Shape type 'Sphere'", "no Shape types are registered"}));
}

TEST_F(FactoryFixture, WrongKindTypeName) {
  auto c = factory.build(Kind::Shape, json::parse(R"({"type": "MatA"})"), "/bodies/0/shape");
  EXPECT_EQ(c, nullptr);
  EXPECT_TRUE(hasProblem(problems(), "/bodies/0/shape/type",
                         {"'MatA' is a Material", "from plugin 'fakes'", "a Shape is expected"}));
}

TEST_F(FactoryFixture, MalformedSpecifications) {
  factory.build(Kind::Engine, json(3), "/engines/0");
  EXPECT_TRUE(hasProblem(problems(), "/engines/0", {"expected an Engine", "not an integer"}));
  factory.build(Kind::Engine, json::parse(R"({"label": "x"})"), "/engines/1");
  EXPECT_TRUE(hasProblem(problems(), "/engines/1", {"missing required key 'type'", "CountingEngine"}));
  factory.build(Kind::Engine, json::parse(R"({"type": 5})"), "/engines/2");
  EXPECT_TRUE(hasProblem(problems(), "/engines/2/type", {"'type' must be a string, not an integer"}));
}

TEST_F(FactoryFixture, ExceptionsFromTheConstructorBecomeProblems) {
  EXPECT_EQ(buildEngine(json::parse(R"({"explode": true})")), nullptr);
  EXPECT_TRUE(hasProblem(problems(), "/engines/0", {"FakeEngine: 'explode' was set"}));
  EXPECT_EQ(buildEngine(json::parse(R"({"complain": true})")), nullptr);
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/gain", {"the gain does not suit me"}));
  EXPECT_EQ(buildEngine(json::parse(R"({"badTag": true})")), nullptr);
  EXPECT_TRUE(hasProblem(problems(), "/engines/0/tags/1", {"FakeEngine: the second tag is not a word"}));
  EXPECT_TRUE(factory.builtOfKind(Kind::Engine).empty());
}

TEST_F(FactoryFixture, NestedComponentListsGetTheirOwnPointers) {
  auto c = factory.build(Kind::Engine,
                         json::parse(R"({"type": "FakeCollider", "bounders": ["Bo1_A", {"type": "Bo1_Wal"}, "MatA"]})"),
                         "/engines/1");
  EXPECT_EQ(c, nullptr);
  EXPECT_EQ(problems().size(), 2u) << fakes::listProblems(problems());
  EXPECT_TRUE(hasProblem(problems(), "/engines/1/bounders/1/type",
                         {"unknown BoundFunctor type 'Bo1_Wal'; did you mean 'Bo1_Wall'"}));
  EXPECT_TRUE(hasProblem(problems(), "/engines/1/bounders/2/type", {"'MatA' is a Material", "BoundFunctor"}));
  factory.build(Kind::Engine, json::parse(R"({"type": "FakeCollider", "bounders": "Bo1_A"})"), "/engines/2");
  EXPECT_TRUE(hasProblem(problems(), "/engines/2/bounders", {"must be an array of components, not a string"}));
}

TEST_F(FactoryFixture, NestedComponentsAreBuiltAndFilled) {
  json filled;
  auto c =
      factory.build(Kind::Engine, json::parse(R"({"type": "FakeCollider", "bounders": ["Bo1_A", {"type": "Bo1_B"}]})"),
                    "/engines/1", &filled);
  ASSERT_NE(c, nullptr) << fakes::listProblems(problems());
  ASSERT_EQ(factory.builtOfKind(Kind::BoundFunctor).size(), 2u);
  EXPECT_EQ(factory.builtOfKind(Kind::BoundFunctor)[0]->typeName, "Bo1_A");
  EXPECT_EQ(factory.builtOfKind(Kind::BoundFunctor)[1]->typeName, "Bo1_B");
  EXPECT_EQ(filled["bounders"][0]["type"], "Bo1_A");
  EXPECT_EQ(filled["bounders"][1]["label"], "");
  EXPECT_EQ(filled["verletDist"], 0.05);
}

TEST_F(FactoryFixture, ExtraKeysAreIgnoredByValidate) {
  const TypeInfo* t = kernel->registry().find("ShapeA");
  ASSERT_NE(t, nullptr);
  auto p = factory.validate(*t, json::parse(R"({"radius": 2, "pos": [0, 0, 0]})"), "/bodies/0", {"pos"});
  ASSERT_TRUE(p.has_value()) << fakes::listProblems(problems());
  EXPECT_EQ(p->real("radius"), 2.0);
  EXPECT_FALSE(p->has("pos"));
}

TEST(JsonTypeName, Names) {
  EXPECT_EQ(jsonTypeName(json()), "null");
  EXPECT_EQ(jsonTypeName(json::object()), "an object");
  EXPECT_EQ(jsonTypeName(json::array()), "an array");
  EXPECT_EQ(jsonTypeName(json("s")), "a string");
  EXPECT_EQ(jsonTypeName(json(true)), "a boolean");
  EXPECT_EQ(jsonTypeName(json(3)), "an integer");
  EXPECT_EQ(jsonTypeName(json(3u)), "an integer");
  EXPECT_EQ(jsonTypeName(json(3.5)), "a number");
}

}  // namespace
}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "Fakes.hpp"
#include "sudodem/Rng.hpp"
#include "sudodem/kernel/Expression.hpp"

namespace sudodem {
namespace {

using fakes::contains;

std::string errorOf(Expression& e, const std::string& text) {
  try {
    const double v = e.evaluate(text);
    return "no error (value " + std::to_string(v) + ")";
  } catch (const ExpressionError& err) {
    return err.what();
  }
}

TEST(Expression, Arithmetic) {
  Expression e;
  EXPECT_DOUBLE_EQ(e.evaluate("0.2*0.01"), 0.2 * 0.01);
  EXPECT_DOUBLE_EQ(e.evaluate("1 + 2*3 - 4/8"), 6.5);
  EXPECT_DOUBLE_EQ(e.evaluate("-(2^3)"), -8.0);
  EXPECT_DOUBLE_EQ(e.evaluate("1e-5"), 1e-5);
}

TEST(Expression, Variables) {
  Expression e;
  e.setVariable("R", 0.5);
  e.setVariable("num_x", 4);
  EXPECT_TRUE(e.hasVariable("R"));
  EXPECT_FALSE(e.hasVariable("r"));
  EXPECT_DOUBLE_EQ(e.evaluate("2*R*num_x - R"), 3.5);
  // Changing a value is seen by the next evaluation.
  e.setVariable("R", 2);
  EXPECT_DOUBLE_EQ(e.evaluate("2*R*num_x - R"), 14.0);
  // A variable added after the first evaluation is known too.
  e.setVariable("late", 7);
  EXPECT_DOUBLE_EQ(e.evaluate("late + R"), 9.0);
  EXPECT_EQ(e.variableNames(), (std::vector<std::string>{"R", "late", "num_x"}));
}

TEST(Expression, Functions) {
  Expression e;
  EXPECT_DOUBLE_EQ(e.evaluate("atan(0.3)"), std::atan(0.3));
  EXPECT_DOUBLE_EQ(e.evaluate("sqrt(2)"), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(e.evaluate("pow(2, 10)"), 1024.0);
  EXPECT_DOUBLE_EQ(e.evaluate("pow(9, 0.5)"), 3.0);
  EXPECT_DOUBLE_EQ(e.evaluate("atan2(1, -1)"), 0.75 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(e.evaluate("atan2(-1, 0)"), -0.5 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(e.evaluate("min(3, 1, 2)"), 1.0);
  EXPECT_DOUBLE_EQ(e.evaluate("max(3, 1, 2)"), 3.0);
  EXPECT_DOUBLE_EQ(e.evaluate("min(-2, 5)"), -2.0);
  EXPECT_DOUBLE_EQ(e.evaluate("floor(2.7)"), 2.0);
  EXPECT_DOUBLE_EQ(e.evaluate("ceil(2.1)"), 3.0);
  EXPECT_DOUBLE_EQ(e.evaluate("fmod(7, 3)"), 1.0);
  EXPECT_DOUBLE_EQ(e.evaluate("sin(0.5)^2 + cos(0.5)^2"), 1.0);
  EXPECT_DOUBLE_EQ(e.evaluate("exp(1)"), std::exp(1.0));
  EXPECT_DOUBLE_EQ(e.evaluate("ln(exp(2))"), 2.0);
  EXPECT_DOUBLE_EQ(e.evaluate("log10(1000)"), 3.0);
  EXPECT_DOUBLE_EQ(e.evaluate("abs(-3)"), 3.0);
}

TEST(Expression, EveryAdvertisedFunctionExists) {
  Rng rng(1);
  Expression e;
  e.setRng(&rng);
  e.setCriticalTimeStep([] { return 1e-6; });
  for (const auto& f : Expression::functionNames()) {
    // One argument for most; the two-argument ones accept two; variadic ones accept two too.
    const bool two = f == "atan2" || f == "pow" || f == "fmod" || f == "min" || f == "max" || f == "sum" ||
                     f == "avg" || f == "uniform" || f == "normal";
    const bool none = f == "PWaveTimeStep";
    const std::string text = f + (none ? "()" : two ? "(0.5, 0.25)" : "(0.5)");
    EXPECT_NO_THROW(e.evaluate(text)) << text << ": " << errorOf(e, text);
  }
}

TEST(Expression, PWaveTimeStepOnlyWhereTheLoaderSetsIt) {
  Expression e;
  EXPECT_TRUE(contains(errorOf(e, "0.3*PWaveTimeStep()"), "it can be used in 'dt' only"))
      << errorOf(e, "0.3*PWaveTimeStep()");
  double crit = 2e-6;
  e.setCriticalTimeStep([&crit] { return crit; });
  EXPECT_DOUBLE_EQ(e.evaluate("0.3*PWaveTimeStep()"), 0.3 * 2e-6);
  // Not folded into a constant: the cached parser asks again.
  crit = 4e-6;
  EXPECT_DOUBLE_EQ(e.evaluate("0.3*PWaveTimeStep()"), 0.3 * 4e-6);
  e.setCriticalTimeStep([]() -> double { throw std::runtime_error("PWaveTimeStep() is undefined: no bodies"); });
  EXPECT_TRUE(contains(errorOf(e, "PWaveTimeStep()"), "undefined: no bodies")) << errorOf(e, "PWaveTimeStep()");
}

TEST(Expression, Constants) {
  Expression e;
  EXPECT_DOUBLE_EQ(e.evaluate("pi"), std::numbers::pi);
  EXPECT_DOUBLE_EQ(e.evaluate("2*pi"), 2 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(e.evaluate("e"), std::numbers::e);
}

TEST(Expression, UnknownNameIsNamedWithASuggestion) {
  Expression e;
  e.setVariable("radius", 0.5);
  const std::string m = errorOf(e, "2*raduis");
  EXPECT_TRUE(contains(m, "unknown name 'raduis'")) << m;
  EXPECT_TRUE(contains(m, "did you mean 'radius'")) << m;
  EXPECT_TRUE(contains(m, "variables: radius")) << m;
  EXPECT_TRUE(contains(m, "2*raduis")) << m;  // the expression itself
}

TEST(Expression, UnknownFunctionGetsASuggestion) {
  Expression e;
  const std::string m = errorOf(e, "sqr(4)");
  EXPECT_TRUE(contains(m, "'sqr'")) << m;
  EXPECT_TRUE(contains(m, "'sqrt'")) << m;
}

TEST(Expression, UnknownNameWithoutVariables) {
  Expression e;
  const std::string m = errorOf(e, "R*2");
  EXPECT_TRUE(contains(m, "unknown name 'R'")) << m;
  EXPECT_TRUE(contains(m, "defines no variables")) << m;
}

TEST(Expression, SyntaxErrorIsAnExpressionError) {
  Expression e;
  EXPECT_THROW(e.evaluate("2*(3"), ExpressionError);
  EXPECT_THROW(e.evaluate(""), ExpressionError);
  EXPECT_THROW(e.evaluate("1 +"), ExpressionError);
  const std::string m = errorOf(e, "2*(3");
  EXPECT_TRUE(contains(m, "2*(3")) << m;
}

TEST(Expression, UniformIsReproducibleFromTheSeedAndInRange) {
  Rng rng(42), reference(42);
  Expression e;
  e.setRng(&rng);
  for (int i = 0; i < 1000; ++i) {
    const double v = e.evaluate("uniform(0.4, 0.9)");
    // Exactly one draw per call, in order: the same numbers as the generator itself gives.
    EXPECT_EQ(v, reference.uniform(0.4, 0.9)) << "draw " << i;
    EXPECT_GE(v, 0.4);
    EXPECT_LT(v, 0.9);
  }
}

TEST(Expression, NormalIsReproducibleFromTheSeed) {
  Rng rng(7), reference(7);
  Expression e;
  e.setRng(&rng);
  for (int i = 0; i < 101; ++i) EXPECT_EQ(e.evaluate("normal(1, 0.5)"), reference.normal(1, 0.5)) << "draw " << i;
}

TEST(Expression, TwoDrawsInOneExpression) {
  Rng rng(3), reference(3);
  Expression e;
  e.setRng(&rng);
  const double a = reference.uniform(0, 1), b = reference.uniform(0, 10);
  EXPECT_DOUBLE_EQ(e.evaluate("uniform(0, 1) + uniform(0, 10)"), a + b);
}

TEST(Expression, DifferentSeedsGiveDifferentDraws) {
  Rng r1(1), r2(2);
  Expression e1, e2;
  e1.setRng(&r1);
  e2.setRng(&r2);
  int same = 0;
  for (int i = 0; i < 20; ++i) same += e1.evaluate("uniform(0, 1)") == e2.evaluate("uniform(0, 1)") ? 1 : 0;
  EXPECT_LT(same, 20);
}

TEST(Expression, RandomFunctionsWithoutAnRngAreAnError) {
  Expression e;
  for (const char* text : {"uniform(0, 1)", "normal(0, 1)", "1 + uniform(0, 1)"}) {
    const std::string m = errorOf(e, text);
    EXPECT_TRUE(contains(m, "random numbers are not available")) << text << ": " << m;
  }
  // Once an Rng is given they work.
  Rng rng(5);
  e.setRng(&rng);
  EXPECT_NO_THROW(e.evaluate("uniform(0, 1)"));
  e.setRng(nullptr);
  EXPECT_THROW(e.evaluate("uniform(0, 1)"), ExpressionError);
}

}  // namespace
}  // namespace sudodem

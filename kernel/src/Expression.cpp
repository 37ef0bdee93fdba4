// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/Expression.hpp"

#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "sudodem/kernel/Diagnostics.hpp"

namespace sudodem {

namespace {
// muParser callbacks are plain functions; the generator in use is set around each evaluation.
thread_local Rng* currentRng = nullptr;
thread_local const std::function<double()>* currentCritical = nullptr;

Rng& rngOrThrow() {
  if (currentRng == nullptr) throw mu::ParserError("random numbers are not available here");
  return *currentRng;
}
double fnUniform(double a, double b) { return rngOrThrow().uniform(a, b); }
double fnNormal(double m, double s) { return rngOrThrow().normal(m, s); }
double fnAtan2(double y, double x) { return std::atan2(y, x); }
double fnPow(double x, double y) { return std::pow(x, y); }
double fnFloor(double x) { return std::floor(x); }
double fnCeil(double x) { return std::ceil(x); }
double fnFmod(double x, double y) { return std::fmod(x, y); }
double fnPWaveTimeStep() {
  if (currentCritical == nullptr || !*currentCritical)
    throw mu::ParserError("PWaveTimeStep() needs the scene's bodies: it can be used in 'dt' only");
  try {
    return (*currentCritical)();
  } catch (const std::exception& e) {
    throw mu::ParserError(e.what());
  }
}
}  // namespace

struct Expression::Impl {
  // One parser per expression text: a generator evaluates the same template expressions
  // for every body, and muParser keeps the compiled form of an expression between calls.
  std::unordered_map<std::string, std::unique_ptr<mu::Parser>> parsers;
};

Expression::Expression() : impl_(std::make_unique<Impl>()) {}
Expression::~Expression() = default;

void Expression::setVariable(const std::string& name, double value) {
  auto [it, added] = vars_.try_emplace(name, value);
  if (!added) it->second = value;
  if (added) dirty_ = true;
}

std::vector<std::string> Expression::variableNames() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : vars_) out.push_back(k);
  return out;
}

std::vector<std::string> Expression::functionNames() {
  return {"sin", "cos",   "tan",  "asin", "acos",  "atan", "atan2", "sinh",    "cosh",  "tanh",
          "exp", "log",   "ln",   "log2", "log10", "sqrt", "abs",   "sign",    "rint",  "min",
          "max", "floor", "ceil", "pow",  "fmod",  "sum",  "avg",   "uniform", "normal"};
}

double Expression::evaluate(const std::string& text) {
  if (dirty_) {
    impl_->parsers.clear();
    dirty_ = false;
  }
  auto& slot = impl_->parsers[text];
  const bool fresh = !slot;
  if (fresh) slot = std::make_unique<mu::Parser>();
  auto& p = *slot;
  currentRng = rng_;
  currentCritical = &critical_;
  try {
    if (fresh) {
      p.DefineConst("pi", std::numbers::pi);
      p.DefineConst("e", std::numbers::e);
      p.DefineFun("uniform", fnUniform, false);
      p.DefineFun("normal", fnNormal, false);
      p.DefineFun("atan2", fnAtan2);
      p.DefineFun("pow", fnPow);
      p.DefineFun("floor", fnFloor);
      p.DefineFun("ceil", fnCeil);
      p.DefineFun("fmod", fnFmod);
      // Not optimisable: its value is the scene's, not a constant of the text.
      p.DefineFun("PWaveTimeStep", fnPWaveTimeStep, false);
      for (auto& [k, v] : vars_) p.DefineVar(k, &v);
    }
    if (fresh) p.SetExpr(text);
    const double v = p.Eval();
    currentRng = nullptr;
    currentCritical = nullptr;
    return v;
  } catch (mu::Parser::exception_type& e) {
    currentRng = nullptr;
    currentCritical = nullptr;
    impl_->parsers.erase(text);
    const std::string tok = e.GetToken();
    if (e.GetCode() == mu::ecUNASSIGNABLE_TOKEN && std::find(broken_.begin(), broken_.end(), tok) != broken_.end()) {
      throw ExpressionError(
          "\"" + text + "\" uses variable '" + tok + "', which has an error (see /variables/" + tok + ")", tok);
    }
    if (e.GetCode() == mu::ecUNASSIGNABLE_TOKEN && !tok.empty()) {
      std::vector<std::string> known = variableNames();
      for (const auto& f : functionNames()) known.push_back(f);
      known.push_back("pi");
      throw ExpressionError(unknownNameMessage("unknown name", tok, " in expression \"" + text + "\"", known,
                                               variableNames(), "variables", "(the scene defines no variables)"),
                            tok);
    }
    throw ExpressionError("cannot evaluate \"" + text + "\": " + e.GetMsg());
  }
}

}  // namespace sudodem

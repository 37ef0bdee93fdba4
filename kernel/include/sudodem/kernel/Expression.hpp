// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sudodem/Rng.hpp"

namespace sudodem {

class ExpressionError : public std::runtime_error {
 public:
  explicit ExpressionError(const std::string& message, std::string unknownName = {})
      : std::runtime_error(message), unknownName_(std::move(unknownName)) {}
  /// The undefined name the expression used, if that was the problem.
  const std::string& unknownName() const { return unknownName_; }

 private:
  std::string unknownName_;
};

/// Evaluates numeric expressions ("atan(0.3)", "2*R*nx - R", "uniform(0.4, 0.9)") over
/// named variables, with muParser. Random functions draw from the Rng given to it, so a
/// scene is reproducible from its seed.
class Expression {
 public:
  Expression();
  ~Expression();
  Expression(const Expression&) = delete;
  Expression& operator=(const Expression&) = delete;

  void setVariable(const std::string& name, double value);
  bool hasVariable(const std::string& name) const { return vars_.count(name) != 0; }
  double variable(const std::string& name) const { return vars_.at(name); }
  void removeVariable(const std::string& name) {
    if (vars_.erase(name) != 0) dirty_ = true;
  }
  std::vector<std::string> variableNames() const;
  void setRng(Rng* rng) { rng_ = rng; }
  /// What PWaveTimeStep() evaluates to: the scene's critical time step, which needs the
  /// bodies, so the loader sets it only where they exist ('dt'); unset, the function is
  /// refused with a message saying where it can be used.
  void setCriticalTimeStep(std::function<double()> f) { critical_ = std::move(f); }
  /// A variable the scene defines but that could not be evaluated (messages point there).
  void markBroken(const std::string& name) { broken_.push_back(name); }

  /// Throws ExpressionError with a message that names unknown variables and near misses.
  double evaluate(const std::string& text);

  /// The function names available in expressions (for messages and docs).
  static std::vector<std::string> functionNames();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::map<std::string, double> vars_;  // node-based: addresses stay valid for muParser
  std::vector<std::string> broken_;
  bool dirty_ = true;
  Rng* rng_ = nullptr;
  std::function<double()> critical_;
};

}  // namespace sudodem

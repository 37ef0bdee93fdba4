// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <nlohmann/json.hpp>

#include "sudodem/kernel/Diagnostics.hpp"
#include "sudodem/kernel/Expression.hpp"

namespace sudodem {

/// Turns a scene's `variables` into values of the expression evaluator. A variable may use
/// others of the same object whatever their order (docs/user-guide.md, "The scene file"), so definitions
/// are retried until none makes progress; what is left is either a cycle or an unknown name,
/// and each is reported as such rather than as the evaluator's first failure.
class VariableResolver {
 public:
  VariableResolver(Expression& expr, Diagnostics& diag) : expr_(expr), diag_(diag) {}

  void resolve(const nlohmann::json& variables, const std::string& pointer = "/variables");

 private:
  Expression& expr_;
  Diagnostics& diag_;
};

}  // namespace sudodem

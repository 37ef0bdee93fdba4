// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/VariableResolver.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "sudodem/kernel/ComponentFactory.hpp"

namespace sudodem {

using nlohmann::json;

void VariableResolver::resolve(const json& vars, const std::string& pointer) {
  Expression& expr = expr_;
  Diagnostics& diag = diag_;
  if (!vars.is_object()) {
    diag.error(pointer, "'variables' must be an object of name: number or expression, not " + jsonTypeName(vars));
    return;
  }
  std::vector<std::string> pending;
  for (auto it = vars.begin(); it != vars.end(); ++it) {
    const std::string& name = it.key();
    bool valid = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_');
    for (char c : name) valid = valid && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    if (!valid) {
      diag.error(pointer + "/" + pointerEscape(name),
                 "variable names are letters, digits and '_', starting with a letter");
      continue;
    }
    const auto fns = Expression::functionNames();
    if (name == "pi" || name == "e" || std::find(fns.begin(), fns.end(), name) != fns.end()) {
      diag.error(pointer + "/" + pointerEscape(name),
                 "'" + name + "' is a built-in " + std::string(name == "pi" || name == "e" ? "constant" : "function") +
                     " of expressions; choose another variable name");
      continue;
    }
    if (!it->is_number() && !it->is_string()) {
      diag.error(pointer + "/" + pointerEscape(name),
                 "a variable must be a number or an expression string, not " + jsonTypeName(*it));
      continue;
    }
    pending.push_back(name);
  }
  std::map<std::string, ExpressionError> lastError;
  while (!pending.empty()) {
    std::vector<std::string> still;
    for (const auto& name : pending) {
      const json& v = vars[name];
      if (v.is_number()) {
        expr.setVariable(name, v.get<double>());
        continue;
      }
      // Unresolved names may be variables defined later in the object: hide those for now.
      try {
        const double x = expr.evaluate(v.get<std::string>());
        if (!std::isfinite(x)) {
          diag.error(pointer + "/" + pointerEscape(name), "evaluates to a non-finite number");
          continue;
        }
        expr.setVariable(name, x);
      } catch (const ExpressionError& e) {
        lastError.insert_or_assign(name, e);
        still.push_back(name);
      }
    }
    if (still.size() == pending.size()) {
      std::vector<std::string> all;
      for (auto it = vars.begin(); it != vars.end(); ++it) all.push_back(it.key());
      for (const auto& name : still) expr.markBroken(name);
      for (const auto& name : still) {
        const ExpressionError& e = lastError.at(name);
        // Follow "a needs b" links: a name that leads back to itself is a cycle.
        std::vector<std::string> chain{name};
        std::string next = e.unknownName();
        while (!next.empty() && lastError.count(next) && std::find(chain.begin(), chain.end(), next) == chain.end()) {
          chain.push_back(next);
          next = lastError.at(next).unknownName();
        }
        const std::string ptr = pointer + "/" + pointerEscape(name);
        if (!next.empty() && std::find(chain.begin(), chain.end(), next) != chain.end()) {
          std::string path;
          for (const auto& c : chain) path += c + " -> ";
          diag.error(ptr, "'" + name +
                              "' cannot be evaluated: the variables are defined through each other (a cycle: " + path +
                              next + ")");
        } else if (!e.unknownName().empty() && !lastError.count(e.unknownName())) {
          // The typo may be of a function as well as of a variable.
          std::vector<std::string> known = all;
          for (const auto& f : Expression::functionNames()) known.push_back(f);
          diag.error(
              ptr, unknownNameMessage("unknown name", e.unknownName(), " in \"" + vars[name].get<std::string>() + "\"",
                                      known, "variables and functions"));
        } else if (e.unknownName().empty()) {
          diag.error(ptr, e.what());
        }
      }
      return;
    }
    pending = std::move(still);
  }
}

}  // namespace sudodem

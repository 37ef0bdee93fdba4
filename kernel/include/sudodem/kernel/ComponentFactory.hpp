// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sudodem/Component.hpp"
#include "sudodem/kernel/Diagnostics.hpp"
#include "sudodem/kernel/Expression.hpp"
#include "sudodem/kernel/Registry.hpp"
#include "sudodem/kernel/SceneSchema.hpp"

namespace sudodem {

/// Validates component specifications against their schemas and builds them. Every problem
/// goes into the Diagnostics (with its JSON pointer); building continues so that the user
/// sees all problems in one run.
class ComponentFactory {
 public:
  ComponentFactory(const Registry& registry, Diagnostics& diag, Expression& expr, int dimension = 3)
      : registry_(registry), diag_(diag), expr_(expr), dimension_(dimension) {}

  /// `spec` is {"type": "Name", ...params} or just "Name". Returns null on error.
  /// `filled`, if given, receives the specification with every default filled in.
  std::shared_ptr<Component> build(Kind kind, const nlohmann::json& spec, const std::string& pointer,
                                   nlohmann::json* filled = nullptr);

  /// Validates `obj` against the schema of `type`, filling defaults and evaluating
  /// expressions. Keys in `extraKeys` are allowed and ignored.
  std::optional<Params> validate(const TypeInfo& type, const nlohmann::json& obj, const std::string& pointer,
                                 const std::set<std::string>& extraKeys = {});

  /// Validates a scene object (a body, a stage, the document...) against its schema with the
  /// same rules as component parameters. `checks` replace the value check of a key (for values
  /// a ParamType cannot describe, e.g. a material label); `deferred` keys are only checked to
  /// be known and present: the caller validates their values later (when their context exists).
  using Check = std::function<std::optional<nlohmann::json>(const nlohmann::json& value, const std::string& pointer)>;
  std::optional<Params> validateObject(const SceneSchema& schema, const nlohmann::json& obj, const std::string& pointer,
                                       const std::map<std::string, Check>& checks = {},
                                       const std::set<std::string>& deferred = {});
  /// One value checked as a parameter with this spec would be (expressions evaluated).
  std::optional<nlohmann::json> value(const ParamSpec& spec, const nlohmann::json& v, const std::string& pointer);

  /// A number or an expression string; records a problem and returns nullopt otherwise.
  std::optional<double> number(const nlohmann::json& v, const std::string& pointer, const std::string& what);
  std::optional<long long> integer(const nlohmann::json& v, const std::string& pointer, const std::string& what);
  std::optional<std::vector<double>> numbers(const nlohmann::json& v, const std::string& pointer, std::size_t n,
                                             const std::string& what);

  /// Every functor built so far, by kind, in scene order (the dispatch tables are built from them).
  const std::vector<std::shared_ptr<Component>>& builtOfKind(Kind k) const;
  /// Drops the record of what was built (a factory that builds bodies while the scene runs
  /// would otherwise keep every shape it ever made).
  void forgetBuilt() { built_.clear(); }

  /// Looks up a type of the given kind; reports unknown or wrong-kind names.
  const TypeInfo* lookup(Kind kind, const std::string& name, const std::string& pointer);

  std::vector<std::string> lookupNames(Kind kind) const { return registry_.namesOfKind(kind); }
  /// The registered shape types whose instances fit a scene of `dimension` (each type is
  /// built once with its defaults, or stand-ins for required values, and asked).
  std::vector<std::string> shapesFitting(int dimension);
  Diagnostics& diagnostics() { return diag_; }
  Expression& expression() { return expr_; }
  int dimension() const { return dimension_; }
  void setDimension(int d) { dimension_ = d; }

 private:
  /// How a validated object names its keys in messages.
  struct Wording {
    std::string unknown;  ///< "unknown parameter", "unknown body key"
    std::string context;  ///< " of Sphere", ""
    std::string missing;  ///< "missing required parameter", "missing required key"
    /// Scene objects: a key without a default may be left out (components: it is required).
    bool nullDefaultIsOptional = false;
  };
  std::optional<Params> checkObject(const Schema& schema, const Wording& wording, const nlohmann::json& obj,
                                    const std::string& pointer, const std::set<std::string>& extraKeys,
                                    const std::map<std::string, Check>& checks, const std::set<std::string>& deferred,
                                    const SceneSchema* scene);
  std::optional<nlohmann::json> checkValue(const ParamSpec& spec, const nlohmann::json& v, const std::string& pointer,
                                           Params& params);
  const Registry& registry_;
  Diagnostics& diag_;
  Expression& expr_;
  int dimension_;
  std::map<Kind, std::vector<std::shared_ptr<Component>>> built_;
  /// shapesFitting()'s answers per type: whether it fits 2D and 3D (nullopt: cannot be built without input).
  std::map<std::string, std::optional<std::pair<bool, bool>>> fits_;
};

/// JSON type name for messages ("a string", "an array").
std::string jsonTypeName(const nlohmann::json& v);

}  // namespace sudodem

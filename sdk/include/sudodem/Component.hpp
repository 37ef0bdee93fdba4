// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sudodem/Params.hpp"
#include "sudodem/Schema.hpp"

namespace sudodem {

class Component;

/// What a component type declares about its parameters, type-erased (Declaration<T> in
/// sudodem/Declaration.hpp is the one implementation): the kernel reads the schema and
/// fills, saves and reads members through it without knowing the type.
class DeclarationBase {
 public:
  DeclarationBase() = default;
  DeclarationBase(const DeclarationBase&) = default;
  DeclarationBase& operator=(const DeclarationBase&) = default;
  virtual ~DeclarationBase() = default;
  virtual const Schema& schema() const = 0;
  /// Copies validated parameter values into the component's members.
  virtual void fill(Component& c, const Params& p) const = 0;
  /// The members' current values, keyed by parameter name.
  virtual nlohmann::json save(const Component& c) const = 0;
  /// A numeric parameter or declared attribute by name.
  virtual bool number(const Component& c, std::string_view name, double& out) const = 0;
  virtual std::vector<std::string> numberNames() const = 0;
  /// Declared read-only attributes (name, doc), for --describe.
  virtual const std::vector<std::pair<std::string, std::string>>& attributeDocs() const = 0;
  /// Whether a stage's `set` may change this type's parameters while the scene runs.
  virtual bool changeable() const = 0;
};

/// Everything a scene names with {"type": ...} derives from Component. A concrete type
/// declares its parameters once (`static void declare(Declaration<T>&)`), its registered
/// name and doc (`kTypeName`, `kTypeDoc`), and is registered with `reg.add<T>()`.
class Component {
 public:
  Component() = default;
  Component(const Component&) = default;
  Component& operator=(const Component&) = default;
  virtual ~Component() = default;

  /// The registered type name (set by the kernel when it builds the component).
  std::string typeName;
  std::string label;
  /// How this component's parameters are declared (set when it is built).
  const DeclarationBase* declaration = nullptr;
  /// The parameters the component was built with: type, every default filled in,
  /// expressions evaluated (set by the kernel; a stage's `set` and SetFriction update it).
  /// Checkpoints rebuild the component from these and then call loadState().
  nlohmann::json parameters;

  /// State that changes while the scene runs (counters, gains, reference sizes, open
  /// stage), for checkpoints. Parameters are not written here: a checkpoint restores them
  /// from the resolved scene it stores. A component without such state keeps the defaults.
  virtual void saveState(nlohmann::json& /*out*/) const {}
  virtual void loadState(const nlohmann::json& /*in*/) {}

  /// Called once the members hold the parameters (and again after a stage's `set`):
  /// derived values are computed here, and a combination of values the schema cannot
  /// judge throws ParamError.
  virtual void configure() {}

  /// A stage's `set` changes parameters of a labelled component while the scene runs. The
  /// kernel has validated the merged parameters against the schema. A type whose
  /// declaration says changeableWhileRunning() takes them (then configure() runs);
  /// otherwise false, and the kernel reports that it cannot be changed after construction.
  virtual bool applyParams(const Params& merged) {
    if (declaration == nullptr || !declaration->changeable()) return false;
    declaration->fill(*this, merged);
    configure();
    return true;
  }

  /// Named numbers readable by recorders as "<label>.<name>": the numeric parameters and
  /// the attributes the type declares.
  virtual bool attribute(std::string_view name, double& out) const {
    return declaration != nullptr && declaration->number(*this, name, out);
  }
  virtual std::vector<std::string> attributeNames() const {
    return declaration != nullptr ? declaration->numberNames() : std::vector<std::string>{};
  }
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "sudodem/Params.hpp"
#include "sudodem/Schema.hpp"

namespace sudodem {

/// Everything a scene names with {"type": ...} derives from Component.
class Component {
 public:
  Component() = default;
  explicit Component(const Params& p) : label(p.has("label") ? p.string("label") : std::string()) {}
  Component(const Component&) = default;
  Component& operator=(const Component&) = default;
  virtual ~Component() = default;

  /// The registered type name (set by the kernel when it builds the component).
  std::string typeName;
  std::string label;
  /// The parameters the component was built with: type, every default filled in,
  /// expressions evaluated (set by the kernel; a stage's `set` and SetFriction update it).
  /// Checkpoints rebuild the component from these and then call loadState().
  nlohmann::json parameters;

  /// State that changes while the scene runs (counters, gains, reference sizes, open
  /// stage), for checkpoints. Parameters are not written here: a checkpoint restores them
  /// from the resolved scene it stores. A component without such state keeps the defaults.
  virtual void saveState(nlohmann::json& /*out*/) const {}
  virtual void loadState(const nlohmann::json& /*in*/) {}

  /// A stage's `set` changes parameters of a labelled component while the scene runs. The
  /// kernel has validated the merged parameters against the schema; a type that can take
  /// new values copies them and returns true, otherwise the kernel reports that the
  /// component cannot be changed after construction.
  virtual bool applyParams(const Params& /*merged*/) { return false; }

  /// Parameters every component accepts.
  static Schema baseSchema() {
    Schema s;
    s.string("label", "", "name by which other parts of the scene refer to this component");
    return s;
  }
};

}  // namespace sudodem

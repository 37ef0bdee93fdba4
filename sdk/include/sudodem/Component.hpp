// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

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

  /// Parameters every component accepts.
  static Schema baseSchema() {
    Schema s;
    s.string("label", "", "name by which other parts of the scene refer to this component");
    return s;
  }
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Component.hpp"
#include "sudodem/Scene.hpp"

namespace sudodem {

/// A one-off change of the scene between or inside steps: at the start of a stage
/// (`stages[i].actions`) or periodically from an ActionRunner engine.
class Action : public Component {
 public:
  using Component::Component;

  /// Called once before the first step, with the whole scene present: a problem the schema
  /// cannot judge (an unknown material label) throws ParamError, reported at load time.
  virtual void check(const Scene& /*scene*/) const {}
  virtual void apply(Scene& scene) = 0;
};

}  // namespace sudodem

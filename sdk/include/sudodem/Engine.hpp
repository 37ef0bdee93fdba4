// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sudodem/Component.hpp"
#include "sudodem/Scene.hpp"

namespace sudodem {

class Engine : public Component {
 public:
  explicit Engine(const Params& p) : Component(p), dead(p.has("dead") && p.boolean("dead")) {}

  bool dead = false;

  /// Called once before step 0, after every body and engine exists.
  virtual void setup(Scene&) {}
  /// Whether to run at this step (periodic engines decide here).
  virtual bool isActivated(const Scene&) { return true; }
  virtual void run(Scene& scene) = 0;
  /// Called once at the end of the run (flush files).
  virtual void finish(Scene&) {}

  /// Named numeric attributes readable by recorders as "<label>.<name>".
  virtual bool attribute(std::string_view, double&) const { return false; }
  virtual std::vector<std::string> attributeNames() const { return {}; }

  static Schema baseSchema() {
    Schema s = Component::baseSchema();
    s.boolean("dead", false, "a dead engine is skipped");
    return s;
  }
};

inline Engine* Scene::findEngine(const std::string& l) const {
  for (const auto& e : engines) {
    if (e->label == l) return e.get();
  }
  return nullptr;
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sudodem/Component.hpp"
#include "sudodem/Declaration.hpp"
#include "sudodem/Scene.hpp"

namespace sudodem {

class Engine : public Component {
 public:
  bool dead = false;

  /// Called once before step 0, after every body and engine exists.
  virtual void setup(Scene&) {}
  /// Whether to run at this step (periodic engines decide here).
  virtual bool isActivated(const Scene&) { return true; }
  virtual void run(Scene& scene) = 0;
  /// Called once at the end of the run (flush files).
  virtual void finish(Scene&) {}

  /// The parameters every engine has (declared before the type's own).
  template <class T>
  static void declareBase(Declaration<T>& d) {
    d.boolean("dead", &Engine::dead, false, "a dead engine is skipped");
  }
};

inline Engine* Scene::findEngine(const std::string& l) const {
  for (const auto& e : engines) {
    if (e->label == l) return e.get();
  }
  return nullptr;
}

}  // namespace sudodem

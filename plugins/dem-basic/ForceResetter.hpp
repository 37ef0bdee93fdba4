// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Engine.hpp"

namespace sudodem {

class ForceResetter : public Engine {
 public:
  explicit ForceResetter(const Params& p) : Engine(p) {}
  static Schema schema() { return Engine::baseSchema(); }
  void run(Scene& scene) override;
};

}  // namespace sudodem

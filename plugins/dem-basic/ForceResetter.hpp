// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Engine.hpp"

namespace sudodem {

class ForceResetter final : public Engine {
 public:
  static constexpr const char* kTypeName = "ForceResetter";
  static constexpr const char* kTypeDoc = "Sets every body's force and torque to zero.";
  void run(Scene& scene) override;
};

}  // namespace sudodem

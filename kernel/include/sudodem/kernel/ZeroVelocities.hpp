// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Action.hpp"
#include "sudodem/Declaration.hpp"

namespace sudodem {

/// The action "ZeroVelocities": stops every body that is not fixed (velocity, angular
/// velocity and angular momentum), as the seed's quiet_ball/quiet_system.
class ZeroVelocities : public Action {
 public:
  static constexpr const char* kTypeName = "ZeroVelocities";
  static constexpr const char* kTypeDoc =
      "Stops every body that is not fixed: velocity, angular velocity and angular momentum are set to zero.";
  static void declare(Declaration<ZeroVelocities>& d);
  void apply(Scene& scene) override;

 private:
  bool includeFixed_ = false;
};

}  // namespace sudodem

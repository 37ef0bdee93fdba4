// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Action.hpp"

namespace sudodem {

/// The action "ZeroVelocities": stops every body that is not fixed (velocity, angular
/// velocity and angular momentum), as the seed's quiet_ball/quiet_system.
class ZeroVelocities : public Action {
 public:
  explicit ZeroVelocities(const Params& p);
  static Schema schema();
  void apply(Scene& scene) override;

 private:
  bool includeFixed_;
};

}  // namespace sudodem

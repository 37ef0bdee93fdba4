// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Types.hpp"

namespace sudodem {

/// Contact physics: stiffnesses and the forces the law last computed (history lives here).
class IPhys {
 public:
  IPhys() = default;
  IPhys(const IPhys&) = default;
  IPhys& operator=(const IPhys&) = default;
  virtual ~IPhys() = default;

  Real kn = 0;
  Real ks = 0;
  Vector3r normalForce = Vector3r::Zero();
  Vector3r shearForce = Vector3r::Zero();

  /// What the law applied this step: the force on body 1 (body 2 gets the opposite) and
  /// the torque on each body. The kernel sums them per body in a fixed order, never with
  /// atomics, so results do not depend on the thread count.
  Vector3r force = Vector3r::Zero();
  Vector3r torque1 = Vector3r::Zero();
  Vector3r torque2 = Vector3r::Zero();
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Types.hpp"

namespace sudodem {

/// Contact geometry: what every geometry shares, so recorders and checkpoints can read it.
/// The normal points from body 1 to body 2; penetrationDepth > 0 means overlap.
class IGeom {
 public:
  IGeom() = default;
  IGeom(const IGeom&) = default;
  IGeom& operator=(const IGeom&) = default;
  virtual ~IGeom() = default;

  Vector3r normal = Vector3r::Zero();
  Vector3r contactPoint = Vector3r::Zero();
  Real penetrationDepth = 0;
};

}  // namespace sudodem

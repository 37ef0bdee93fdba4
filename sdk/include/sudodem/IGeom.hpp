// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <nlohmann/json.hpp>

#include "sudodem/StateIO.hpp"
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

  /// Reference radii of the two bodies at the contact, for stiffness rules that scale
  /// with size (YADE's FrictMat); false where the geometry has none.
  virtual bool referenceRadii(Real& /*r1*/, Real& /*r2*/) const { return false; }

  /// Contact history for checkpoints: a derived type calls the base and adds every member
  /// the next step reads (warm starts, shear increments, frames), so a resumed run is
  /// bit-identical. loadState throws std::runtime_error on a missing key.
  virtual void saveState(nlohmann::json& out) const {
    state::put(out, "normal", normal);
    state::put(out, "contactPoint", contactPoint);
    state::put(out, "penetrationDepth", penetrationDepth);
  }
  virtual void loadState(const nlohmann::json& in) {
    state::get(in, "normal", normal);
    state::get(in, "contactPoint", contactPoint);
    state::get(in, "penetrationDepth", penetrationDepth);
  }
};

}  // namespace sudodem

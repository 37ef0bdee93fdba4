// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/ScGeom.hpp"

namespace sudodem {

/// Geometry of a contact found by the common-normal search (SudoDEM's SuperquadricsGeom):
/// the SDK's incremental contact frame (ScGeom: normal from body 1 to body 2, kinematics of
/// the step, rotation of the frame) plus the two support points. The normal is also the
/// warm start of the next search.
class SuperquadricsGeom : public ScGeom {
 public:
  static constexpr const char* kTypeName = "SuperquadricsGeom";
  using Super = ScGeom;

  Vector3r point1 = Vector3r::Zero();  ///< surface point of body 1 (support in +normal)
  Vector3r point2 = Vector3r::Zero();  ///< surface point of body 2 (support in -normal)
  int solverIterations = 0;

  void saveState(nlohmann::json& out) const override {
    ScGeom::saveState(out);
    state::put(out, "point1", point1);
    state::put(out, "point2", point2);
    state::put(out, "solverIterations", solverIterations);
  }
  void loadState(const nlohmann::json& in) override {
    ScGeom::loadState(in);
    state::get(in, "point1", point1);
    state::get(in, "point2", point2);
    state::get(in, "solverIterations", solverIterations);
  }
};

}  // namespace sudodem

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

  /// At the first touch: the distances of the bodies' centres from the contact point, as
  /// the reference radii of stiffness rules that scale with size (FrictMat, RolFrictMat);
  /// a wall (body 1 when `wall1`) takes the particle's.
  void setReferenceRadii(const Scene& scene, BodyId id1, BodyId id2, bool wall1) {
    const auto& pos = scene.bodies.pos;
    radius2 = (contactPoint - pos[static_cast<std::size_t>(id2)]).norm();
    radius1 = wall1 ? radius2 : (contactPoint - pos[static_cast<std::size_t>(id1)]).norm();
  }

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

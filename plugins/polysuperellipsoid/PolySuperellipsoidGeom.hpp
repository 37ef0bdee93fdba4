// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>

#include "sudodem/ScGeom.hpp"

namespace sudodem {

/// Geometry of a contact of a poly-superellipsoid (SudoDEM's PolySuperellipsoidGeom): the
/// SDK's incremental contact frame (ScGeom: normal from body 1 to body 2, the step's
/// kinematics, the frame's rotation) plus the two surface points and what the next step's
/// search starts from.
class PolySuperellipsoidGeom : public ScGeom {
 public:
  static constexpr const char* kTypeName = "PolySuperellipsoidGeom";
  using Super = ScGeom;

  Vector3r point1 = Vector3r::Zero();  ///< surface point of body 1 (support in +normal)
  Vector3r point2 = Vector3r::Zero();  ///< surface point of body 2 (support in -normal)
  /// The direction the last search ended at (scene frame, unit; zero before any search): the
  /// warm start of the next one. It differs from `normal` only while no contact is made
  /// (ScGeom keeps the normal of the last touch).
  Vector3r warmDirection = Vector3r::Zero();
  int solverIterations = 0;  ///< iterations of the last search (0: closed form, e.g. a wall)

  /// The step's update from a search's answer: points, depth, normal and kinematics
  /// (ScGeom::precompute at the midpoint of the two surface points).
  void update(const Scene& scene, BodyId id1, BodyId id2, const Vector3r& n, const Vector3r& p1, const Vector3r& p2,
              Real depth, int iterations, bool isNew, bool wall1) {
    point1 = p1;
    point2 = p2;
    contactPoint = 0.5 * (p1 + p2);
    penetrationDepth = depth;
    solverIterations = iterations;
    warmDirection = n;
    if (isNew) setReferenceRadii(scene, id1, id2, wall1);
    precompute(scene, id1, id2, n, isNew);
  }

  void saveState(nlohmann::json& out) const override {
    ScGeom::saveState(out);
    state::put(out, "point1", point1);
    state::put(out, "point2", point2);
    state::put(out, "warmDirection", warmDirection);
    state::put(out, "solverIterations", solverIterations);
  }
  void loadState(const nlohmann::json& in) override {
    ScGeom::loadState(in);
    state::get(in, "point1", point1);
    state::get(in, "point2", point2);
    state::get(in, "warmDirection", warmDirection);
    state::get(in, "solverIterations", solverIterations);
  }
};

}  // namespace sudodem

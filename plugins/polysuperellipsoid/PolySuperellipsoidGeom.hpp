// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>

#include "sudodem/SurfacePointsGeom.hpp"

namespace sudodem {

/// Geometry of a contact of a poly-superellipsoid (SudoDEM's PolySuperellipsoidGeom): the
/// SDK's incremental contact frame (ScGeom: normal from body 1 to body 2, the step's
/// kinematics, the frame's rotation) plus the two surface points and what the next step's
/// search starts from.
class PolySuperellipsoidGeom : public SurfacePointsGeom {
 public:
  static constexpr const char* kTypeName = "PolySuperellipsoidGeom";
  using Super = SurfacePointsGeom;

  /// The direction the last search ended at (scene frame, unit; zero before any search): the
  /// warm start of the next one. It differs from `normal` only while no contact is made
  /// (ScGeom keeps the normal of the last touch).
  Vector3r warmDirection = Vector3r::Zero();
  int solverIterations = 0;  ///< iterations of the last search (0: closed form, e.g. a wall)

  /// The step's update from a search's answer: points, depth, normal and kinematics
  /// (ScGeom::precompute at the midpoint of the two surface points).
  void update(const Scene& scene, BodyId id1, BodyId id2, const Vector3r& n, const Vector3r& p1, const Vector3r& p2,
              Real depth, int iterations, bool isNew, bool wall1) {
    setSurfacePoints(scene, id1, id2, n, p1, p2, depth, isNew, wall1);
    solverIterations = iterations;
    warmDirection = n;
  }

  void saveState(nlohmann::json& out) const override {
    SurfacePointsGeom::saveState(out);
    state::put(out, "warmDirection", warmDirection);
    state::put(out, "solverIterations", solverIterations);
  }
  void loadState(const nlohmann::json& in) override {
    SurfacePointsGeom::loadState(in);
    state::get(in, "warmDirection", warmDirection);
    state::get(in, "solverIterations", solverIterations);
  }
};

}  // namespace sudodem

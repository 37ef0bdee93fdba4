// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/SurfacePointsGeom.hpp"

namespace sudodem {

/// Geometry of a contact of a 2D superellipse (SudoDEM's SuperellipseGeom): the SDK's
/// incremental contact frame (ScGeom; the normal lies in the x-y plane) plus the two
/// surface points and the normal's angle, which the next step's search starts from.
class SuperellipseGeom : public SurfacePointsGeom {
 public:
  static constexpr const char* kTypeName = "SuperellipseGeom";
  using Super = SurfacePointsGeom;

  Real angle = 0;       ///< angle of the normal in the x-y plane (warm start)
  int evaluations = 0;  ///< support-pair evaluations of the last search (0: closed form)

  /// The step's update from a search's answer: points, depth, normal and kinematics
  /// (ScGeom::precompute at the midpoint of the two surface points, rigid-body velocities
  /// there; SudoDEM's 2D geometry approximates the branch vectors along the normal).
  void update(const Scene& scene, BodyId id1, BodyId id2, const Vector3r& n, Real theta, const Vector3r& p1,
              const Vector3r& p2, Real depth, int evals, bool isNew, bool wall1) {
    setSurfacePoints(scene, id1, id2, n, p1, p2, depth, isNew, wall1);
    angle = theta;
    evaluations = evals;
  }

  void saveState(nlohmann::json& out) const override {
    SurfacePointsGeom::saveState(out);
    state::put(out, "angle", angle);
    state::put(out, "evaluations", evaluations);
  }
  void loadState(const nlohmann::json& in) override {
    SurfacePointsGeom::loadState(in);
    state::get(in, "angle", angle);
    state::get(in, "evaluations", evaluations);
  }
};

}  // namespace sudodem

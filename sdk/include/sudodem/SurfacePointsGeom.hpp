// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/ScGeom.hpp"
#include "sudodem/StateIO.hpp"

namespace sudodem {

/// A contact found by a search on two support functions (common normal, GJK/EPA, the
/// planar search): the SDK's incremental contact frame (ScGeom: normal from body 1 to body
/// 2, the step's kinematics, the frame's rotation) plus the two surface points the search
/// ended at, whose midpoint is the contact point. The superquadric, poly-superellipsoid, GJK
/// and 2D superellipse geometries add what their next search starts from.
class SurfacePointsGeom : public ScGeom {
 public:
  static constexpr const char* kTypeName = "SurfacePointsGeom";
  using Super = ScGeom;

  Vector3r point1 = Vector3r::Zero();  ///< surface point of body 1 (along +normal)
  Vector3r point2 = Vector3r::Zero();  ///< surface point of body 2 (along -normal)

  /// The step's update from a search's answer: points, depth, normal and kinematics
  /// (ScGeom::precompute at the midpoint of the two points, rigid-body velocities there).
  /// A new contact takes its reference radii from the distances of that midpoint to the
  /// bodies' centres (`wall1`: body 1 is a wall, which has none).
  void setSurfacePoints(const Scene& scene, BodyId id1, BodyId id2, const Vector3r& n, const Vector3r& p1,
                        const Vector3r& p2, Real depth, bool isNew, bool wall1) {
    point1 = p1;
    point2 = p2;
    contactPoint = 0.5 * (p1 + p2);
    penetrationDepth = depth;
    if (isNew) setReferenceRadii(scene, id1, id2, wall1);
    precompute(scene, id1, id2, n, isNew);
  }

  void saveState(nlohmann::json& out) const override {
    ScGeom::saveState(out);
    state::put(out, "point1", point1);
    state::put(out, "point2", point2);
  }
  void loadState(const nlohmann::json& in) override {
    ScGeom::loadState(in);
    state::get(in, "point1", point1);
    state::get(in, "point2", point2);
  }
};

}  // namespace sudodem

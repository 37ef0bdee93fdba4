// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cmath>

#include "sudodem/IGeom.hpp"
#include "sudodem/Scene.hpp"

namespace sudodem {

/// Geometry of a contact found by the common-normal search (SudoDEM's SuperquadricsGeom):
/// the two support points, the kinematics of the step and the rotation of the contact
/// frame. The normal (from body 1 to body 2) is also the warm start of the next search.
class SuperquadricsGeom : public IGeom {
 public:
  Vector3r point1 = Vector3r::Zero();  ///< surface point of body 1 (support in +normal)
  Vector3r point2 = Vector3r::Zero();  ///< surface point of body 2 (support in -normal)
  Vector3r shearInc = Vector3r::Zero();
  Vector3r relativeVn = Vector3r::Zero();  ///< normal part of v2 - v1 at the contact point
  Vector3r relativeVs = Vector3r::Zero();  ///< tangential part
  Vector3r orthonormalAxis = Vector3r::Zero();
  Vector3r twistAxis = Vector3r::Zero();
  bool isShearNew = true;  ///< first step of this touch: the shear force starts from zero
  int solverIterations = 0;

  /// Sets the new normal and the kinematics of the step (contactPoint must be set first).
  void precompute(const Scene& scene, BodyId id1, BodyId id2, const Vector3r& newNormal, bool isNew);
  /// Turns a force stored in the previous frame into the current one and projects it back
  /// onto the tangent plane.
  void saveState(nlohmann::json& out) const override {
    IGeom::saveState(out);
    state::put(out, "point1", point1);
    state::put(out, "point2", point2);
    state::put(out, "shearInc", shearInc);
    state::put(out, "relativeVn", relativeVn);
    state::put(out, "relativeVs", relativeVs);
    state::put(out, "orthonormalAxis", orthonormalAxis);
    state::put(out, "twistAxis", twistAxis);
    state::put(out, "isShearNew", isShearNew);
    state::put(out, "solverIterations", solverIterations);
  }
  void loadState(const nlohmann::json& in) override {
    IGeom::loadState(in);
    state::get(in, "point1", point1);
    state::get(in, "point2", point2);
    state::get(in, "shearInc", shearInc);
    state::get(in, "relativeVn", relativeVn);
    state::get(in, "relativeVs", relativeVs);
    state::get(in, "orthonormalAxis", orthonormalAxis);
    state::get(in, "twistAxis", twistAxis);
    state::get(in, "isShearNew", isShearNew);
    state::get(in, "solverIterations", solverIterations);
  }

  void rotate(Vector3r& f) const {
    f -= f.cross(orthonormalAxis);
    f -= f.cross(twistAxis);
    f -= normal.dot(f) * normal;
  }
};

/// The warm start of the next search: the normal turned once more by the rotation it made
/// during the last step (n + (n_old x n) x n, second order in the step). The search then
/// starts within the motion's change of rate of the optimum and usually needs a single
/// evaluation.
inline Vector3r predictedNormal(const SuperquadricsGeom& g) {
  if (g.isShearNew) return g.normal;
  const Vector3r p = g.normal + g.orthonormalAxis.cross(g.normal);
  const Real len = p.norm();
  return len > 0 && std::isfinite(len) ? Vector3r(p / len) : g.normal;
}

}  // namespace sudodem

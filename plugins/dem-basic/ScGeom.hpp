// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/IGeom.hpp"
#include "sudodem/Scene.hpp"

namespace sudodem {

/// Geometry of a contact involving a sphere: normal, overlap, and the shear increment of
/// the step with the rotation of the contact frame (YADE/SudoDEM ScGeom).
class ScGeom : public IGeom {
 public:
  Real radius1 = 0, radius2 = 0;
  Vector3r shearInc = Vector3r::Zero();
  Vector3r orthonormalAxis = Vector3r::Zero();
  Vector3r twistAxis = Vector3r::Zero();

  /// Updates the normal and the kinematics for this step; `isNew` on the first touch.
  void precompute(const Scene& scene, BodyId id1, BodyId id2, const Vector3r& newNormal, bool isNew,
                  bool avoidRatcheting);
  /// Rotates a force stored in the previous contact frame into the current one.
  void saveState(nlohmann::json& out) const override {
    IGeom::saveState(out);
    state::put(out, "radius1", radius1);
    state::put(out, "radius2", radius2);
    state::put(out, "shearInc", shearInc);
    state::put(out, "orthonormalAxis", orthonormalAxis);
    state::put(out, "twistAxis", twistAxis);
  }
  void loadState(const nlohmann::json& in) override {
    IGeom::loadState(in);
    state::get(in, "radius1", radius1);
    state::get(in, "radius2", radius2);
    state::get(in, "shearInc", shearInc);
    state::get(in, "orthonormalAxis", orthonormalAxis);
    state::get(in, "twistAxis", twistAxis);
  }

  void rotate(Vector3r& f) const {
    f -= f.cross(orthonormalAxis);
    f -= f.cross(twistAxis);
  }
};

}  // namespace sudodem

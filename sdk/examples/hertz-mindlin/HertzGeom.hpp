// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/IGeom.hpp"
#include "sudodem/Scene.hpp"

namespace hertzmindlin {

/// Geometry of a Hertzian contact: besides the IGeom fields (normal from body 1 to body 2,
/// contact point, overlap) the effective radius R* = R1 R2 / (R1 + R2) (R for a sphere on
/// a plane), the relative velocity at the contact split into its normal component and the
/// tangential displacement of the step, and the rotation of the contact frame over the
/// step, which the law applies to the shear force it keeps.
class HertzGeom : public sudodem::IGeom {
 public:
  sudodem::Real effectiveRadius = 0;  ///< R* [m]
  sudodem::Real normalVelocity = 0;   ///< (v2 - v1) . n at the contact point; < 0 while approaching [m/s]
  sudodem::Vector3r shearIncrement = sudodem::Vector3r::Zero();  ///< tangential displacement of the step [m]

  /// Sets the normal and the kinematics of this step (call after contactPoint is set).
  /// `isNew`: the first step of the contact, with no previous frame to rotate from.
  void update(const sudodem::Scene& scene, sudodem::BodyId id1, sudodem::BodyId id2, const sudodem::Vector3r& newNormal,
              bool isNew);

  /// Carries a vector of the previous contact plane (the shear force) into the current one:
  /// the rotation of the normal, then the mean spin of the two bodies about it, then a
  /// projection onto the plane that removes what the small-angle rotation leaves out.
  void rotateIntoPlane(sudodem::Vector3r& v) const;

  void saveState(nlohmann::json& out) const override {
    IGeom::saveState(out);
    sudodem::state::put(out, "effectiveRadius", effectiveRadius);
    sudodem::state::put(out, "normalVelocity", normalVelocity);
    sudodem::state::put(out, "shearIncrement", shearIncrement);
    sudodem::state::put(out, "previousNormal", previousNormal_);
    sudodem::state::put(out, "twistAngle", twistAngle_);
  }
  void loadState(const nlohmann::json& in) override {
    IGeom::loadState(in);
    sudodem::state::get(in, "effectiveRadius", effectiveRadius);
    sudodem::state::get(in, "normalVelocity", normalVelocity);
    sudodem::state::get(in, "shearIncrement", shearIncrement);
    sudodem::state::get(in, "previousNormal", previousNormal_);
    sudodem::state::get(in, "twistAngle", twistAngle_);
  }

 private:
  sudodem::Vector3r previousNormal_ = sudodem::Vector3r::Zero();
  sudodem::Real twistAngle_ = 0;  ///< rotation about the normal over the step [rad]
};

}  // namespace hertzmindlin

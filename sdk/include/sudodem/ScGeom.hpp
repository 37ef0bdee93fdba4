// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/IGeom.hpp"
#include "sudodem/Scene.hpp"

namespace sudodem {

/// The incremental contact frame every contact geometry of this code shares (YADE's and
/// SudoDEM's ScGeom): the normal n (from body 1 to body 2), the contact point, the overlap,
/// and what the step did to the frame and to the two surfaces. The convention
/// (docs/design.md, "Contact frame"):
///   - the frame turns from the old normal n0 to the new one n by the small rotation
///     orthonormalAxis = n0 x n, then twists about the NEW normal by
///     twistAxis = (dt/2) (n . (w1 + w2)) n;
///   - rotate(F) carries a force stored in the old frame into the new one and projects it
///     back onto the new tangent plane (turn(M) does it without the projection, for moments);
///   - the relative velocity is v2 - v1 at the contact point (or what the functor sets),
///     split into relativeVn along n and relativeVs in the tangent plane, and the shear
///     increment is dt relativeVs.
/// A pure rolling of the pair therefore creates no shear, a pure twist turns the stored
/// shear force with the bodies, and the shear spring is objective under a rigid rotation
/// of the pair (tests/unit/ContactFrameTest.cpp).
class ScGeom : public IGeom {
 public:
  static constexpr const char* kTypeName = "ScGeom";

  /// Reference radii of the two bodies at the contact, for stiffness rules that scale with
  /// size (kn = 2 E1 R1 E2 R2 / (E1 R1 + E2 R2)); 0 where a geometry has none.
  Real radius1 = 0, radius2 = 0;
  Vector3r shearInc = Vector3r::Zero();
  Vector3r relativeVn = Vector3r::Zero();  ///< normal part of v2 - v1 at the contact point
  Vector3r relativeVs = Vector3r::Zero();  ///< tangential part
  Vector3r orthonormalAxis = Vector3r::Zero();
  Vector3r twistAxis = Vector3r::Zero();
  bool isShearNew = true;  ///< first step of this touch: no stored shear force yet

  bool referenceRadii(Real& r1, Real& r2) const override {
    r1 = radius1;
    r2 = radius2;
    return radius1 > 0 && radius2 > 0;
  }
  /// At the first touch of a shape without a radius of its own: the distances of the
  /// bodies' centres from contactPoint as the reference radii; a wall (body 1 when `wall1`)
  /// takes the particle's.
  void setReferenceRadii(const Scene& scene, BodyId id1, BodyId id2, bool wall1) {
    const auto& pos = scene.bodies.pos;
    radius2 = (contactPoint - pos[static_cast<std::size_t>(id2)]).norm();
    radius1 = wall1 ? radius2 : (contactPoint - pos[static_cast<std::size_t>(id1)]).norm();
  }

  /// Turns the frame to `newNormal` (the first touch starts an unturned frame).
  void turnFrame(const Scene& scene, BodyId id1, BodyId id2, const Vector3r& newNormal, bool isNew) {
    if (isNew) {
      orthonormalAxis.setZero();
      twistAxis.setZero();
    } else {
      const auto& w = scene.bodies.angVel;
      orthonormalAxis = normal.cross(newNormal);
      twistAxis =
          (0.5 * scene.dt * newNormal.dot(w[static_cast<std::size_t>(id1)] + w[static_cast<std::size_t>(id2)])) *
          newNormal;
    }
    isShearNew = isNew;
    normal = newNormal;
  }
  /// The velocity of body 2's surface relative to body 1's at the point x.
  static Vector3r relativeVelocityAt(const Scene& scene, BodyId id1, BodyId id2, const Vector3r& x) {
    const auto& b = scene.bodies;
    const auto i1 = static_cast<std::size_t>(id1), i2 = static_cast<std::size_t>(id2);
    return (b.vel[i2] + b.angVel[i2].cross(x - b.pos[i2])) - (b.vel[i1] + b.angVel[i1].cross(x - b.pos[i1]));
  }
  /// Splits the relative velocity along the (new) normal and sets the shear increment.
  void setRelativeVelocity(Real dt, const Vector3r& relVel) {
    relativeVn = normal.dot(relVel) * normal;
    relativeVs = relVel - relativeVn;
    shearInc = dt * relativeVs;
  }
  /// The step's update with the relative velocity at the contact point (set contactPoint first).
  void precompute(const Scene& scene, BodyId id1, BodyId id2, const Vector3r& newNormal, bool isNew) {
    turnFrame(scene, id1, id2, newNormal, isNew);
    setRelativeVelocity(scene.dt, relativeVelocityAt(scene, id1, id2, contactPoint));
  }

  /// Carries a vector of the previous frame into the current one (the step's rotation of
  /// the frame, no projection): for moments, whose normal part is the twist.
  void turn(Vector3r& v) const {
    v -= v.cross(orthonormalAxis);
    v -= v.cross(twistAxis);
  }
  /// Carries a shear force stored in the previous frame into the current one and projects
  /// it back onto the tangent plane.
  void rotate(Vector3r& f) const {
    turn(f);
    f -= normal.dot(f) * normal;
  }

  void saveState(nlohmann::json& out) const override {
    IGeom::saveState(out);
    state::put(out, "radius1", radius1);
    state::put(out, "radius2", radius2);
    state::put(out, "shearInc", shearInc);
    state::put(out, "relativeVn", relativeVn);
    state::put(out, "relativeVs", relativeVs);
    state::put(out, "orthonormalAxis", orthonormalAxis);
    state::put(out, "twistAxis", twistAxis);
    state::put(out, "isShearNew", isShearNew);
  }
  void loadState(const nlohmann::json& in) override {
    IGeom::loadState(in);
    state::get(in, "radius1", radius1);
    state::get(in, "radius2", radius2);
    state::get(in, "shearInc", shearInc);
    state::get(in, "relativeVn", relativeVn);
    state::get(in, "relativeVs", relativeVs);
    state::get(in, "orthonormalAxis", orthonormalAxis);
    state::get(in, "twistAxis", twistAxis);
    state::get(in, "isShearNew", isShearNew);
  }
};

}  // namespace sudodem

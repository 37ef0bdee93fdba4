// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Functors.hpp"
#include "sudodem/ScGeom.hpp"
#include "sudodem/SphereShape.hpp"

namespace sudodem {

/// Typed on the SDK's SphereShape: any ball-like shape (this plugin's Sphere, the disks of
/// the superellipse2d plugin in a 2D scene) gets these contacts, without a copy of them.
class Ig2_Sphere_Sphere_ScGeom final : public Ig2For<SphereShape, SphereShape, ScGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_Sphere_Sphere_ScGeom";
  static constexpr const char* kTypeDoc = "Contact geometry of two spheres (any SphereShape: Sphere, Disk).";
  static void declare(Declaration<Ig2_Sphere_Sphere_ScGeom>& d);
  bool go(const Scene& scene, const SphereShape& s1, const SphereShape& s2, Contact& c, ScGeom* geom) const override;
  /// With Law2_ScGeom_FrictPhys_CundallStrack: go() and the law's go() in one call, the
  /// radii read from the BodyStore (the shapes' radii) instead of the shape objects.
  FusedContactStep fuse(const LawFunctor& law) const override;

  Real interactionDetectionFactor = 1;
  bool avoidGranularRatcheting = true;

 private:
  /// What go() does with the radii r1, r2; null when the bodies do not touch.
  ScGeom* geometry(const Scene& scene, Real r1, Real r2, Contact& c, ScGeom* geom) const;
  static FusedOutcome cundallStrackStep(const Scene& scene, Contact& c, const GeomFunctor& ig2, const LawFunctor& law);
};

/// The shear increment of a sphere contact without granular ratcheting (YADE/SudoDEM):
/// the surface velocities evaluated with the undeformed radii, scaled so that a pure
/// rolling cycle returns the shear displacement to zero. Or, with avoidRatcheting false,
/// the velocities at the contact point. Shared with Ig2_Wall_Sphere_ScGeom.
/// Inline: called out of line, by the wall's fused step, it cost a call and the reloads
/// of what the caller held in registers.
[[gnu::always_inline]] inline void updateSphereContactFrame(const Scene& scene, const Contact& c, ScGeom& g,
                                                            const Vector3r& newNormal, bool isNew,
                                                            bool avoidRatcheting) {
  g.turnFrame(scene, c.id1, c.id2, newNormal, isNew);
  if (!avoidRatcheting) {
    g.setRelativeVelocity(scene.dt, ScGeom::relativeVelocityAt(scene, c.id1, c.id2, g.contactPoint));
    return;
  }
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Vector3r& n = g.normal;
  const Real alpha = (g.radius1 + g.radius2) / (g.radius1 + g.radius2 - g.penetrationDepth);
  g.setRelativeVelocity(scene.dt, alpha * (b.vel[i2] - b.vel[i1]) + b.angVel[i2].cross(-g.radius2 * n) -
                                      b.angVel[i1].cross(g.radius1 * n));
}

}  // namespace sudodem

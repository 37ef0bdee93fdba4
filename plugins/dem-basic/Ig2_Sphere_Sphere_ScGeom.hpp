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
/// Hidden: called within the plugin only, so without a trip through the PLT (a few percent
/// of the sphere loop).
[[gnu::visibility("hidden")]] void updateSphereContactFrame(const Scene& scene, const Contact& c, ScGeom& g,
                                                            const Vector3r& newNormal, bool isNew,
                                                            bool avoidRatcheting);

}  // namespace sudodem

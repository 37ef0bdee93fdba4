// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Functors.hpp"
#include "sudodem/PlaneShape.hpp"
#include "sudodem/ScGeom.hpp"
#include "sudodem/SphereShape.hpp"

namespace sudodem {

/// Typed on the SDK's PlaneShape and SphereShape (as Ig2_Sphere_Sphere_ScGeom): disks of a
/// 2D scene get the same contacts.
class Ig2_Wall_Sphere_ScGeom final : public Ig2For<PlaneShape, SphereShape, ScGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_Wall_Sphere_ScGeom";
  static constexpr const char* kTypeDoc =
      "Contact geometry of a wall and a sphere (any PlaneShape and SphereShape: Wall, Sphere, Disk; sense 0: both "
      "sides).";
  static void declare(Declaration<Ig2_Wall_Sphere_ScGeom>& d);
  bool go(const Scene& scene, const PlaneShape& wall, const SphereShape& sphere, Contact& c,
          ScGeom* geom) const override;
  /// With Law2_ScGeom_FrictPhys_CundallStrack: go() and the law's go() in one call, the
  /// sphere's radius read from the BodyStore.
  FusedContactStep fuse(const LawFunctor& law) const override;

  bool avoidGranularRatcheting = true;

 private:
  /// What go() does with the sphere's radius r; null when the bodies do not touch.
  ScGeom* geometry(const Scene& scene, const PlaneShape& wall, Real r, Contact& c, ScGeom* geom) const;
  static FusedOutcome cundallStrackStep(const Scene& scene, Contact& c, const GeomFunctor& ig2, const LawFunctor& law);
};

}  // namespace sudodem

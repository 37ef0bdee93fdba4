// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "Ig2_Superellipse_Superellipse_SuperellipseGeom.hpp"
#include "Superellipse.hpp"
#include "SuperellipseGeom.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/SphereShape.hpp"

namespace sudodem {

/// A disk or sphere (body 1, any SphereShape: this plugin's Disk, dem-basic's Sphere)
/// against a superellipse (body 2), with the same planar search (the disk's support point
/// is its centre plus r n).
class Ig2_Sphere_Superellipse_SuperellipseGeom final : public Ig2For<SphereShape, Superellipse, SuperellipseGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_Sphere_Superellipse_SuperellipseGeom";
  static constexpr const char* kTypeDoc =
      "Contact of a disk (any SphereShape) and a 2D superellipse (the same planar search).";
  static void declare(Declaration<Ig2_Sphere_Superellipse_SuperellipseGeom>& d) {
    Ig2_Superellipse_Superellipse_SuperellipseGeom::declareSolverParams(d);
  }
  bool go(const Scene& scene, const SphereShape& disk, const Superellipse& s2, Contact& c,
          SuperellipseGeom* geom) const override;

  int coldSamples = 64;
};

}  // namespace sudodem

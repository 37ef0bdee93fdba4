// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "PolySuperellipsoid.hpp"
#include "PolySuperellipsoidGeom.hpp"
#include "sudodem/CommonNormalSolver.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/SphereShape.hpp"

namespace sudodem {

/// A sphere (body 1, any SphereShape, e.g. dem-basic's Sphere) against a poly-superellipsoid
/// (body 2), with the same common-normal search: the sphere's support point is centre + r c.
class Ig2_Sphere_PolySuperellipsoid_PolySuperellipsoidGeom final
    : public Ig2For<SphereShape, PolySuperellipsoid, PolySuperellipsoidGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_Sphere_PolySuperellipsoid_PolySuperellipsoidGeom";
  static constexpr const char* kTypeDoc =
      "Contact of a sphere and a poly-superellipsoid (the same common-normal search).";
  static void declare(Declaration<Ig2_Sphere_PolySuperellipsoid_PolySuperellipsoidGeom>& d) { declareSolverParams(d); }
  bool go(const Scene& scene, const SphereShape& sphere, const PolySuperellipsoid& s2, Contact& c,
          PolySuperellipsoidGeom* geom) const override;

  CommonNormalSolver solver;
};

}  // namespace sudodem

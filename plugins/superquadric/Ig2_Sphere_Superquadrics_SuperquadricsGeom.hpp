// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "SuperquadricBody.hpp"
#include "Superquadrics.hpp"
#include "SuperquadricsGeom.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/SphereShape.hpp"

namespace sudodem {

/// A sphere (body 1, any SphereShape, e.g. dem-basic's Sphere) against a superquadric
/// (body 2), with the same common-normal search: the sphere's support point is centre + r c.
class Ig2_Sphere_Superquadrics_SuperquadricsGeom final : public Ig2For<SphereShape, Superquadrics, SuperquadricsGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_Sphere_Superquadrics_SuperquadricsGeom";
  static constexpr const char* kTypeDoc = "Contact of a sphere and a superquadric (the same common-normal search).";
  static void declare(Declaration<Ig2_Sphere_Superquadrics_SuperquadricsGeom>& d) { declareSolverParams(d); }
  bool go(const Scene& scene, const SphereShape& sphere, const Superquadrics& s2, Contact& c,
          SuperquadricsGeom* geom) const override;

  CommonNormalSolver solver;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>

#include "SuperquadricsGeom.hpp"

#include "CommonNormalSolver.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

/// A sphere (body 1, any shape type registered as "Sphere": its radius is read through
/// Shape::boundingRadius()) against a superquadric (body 2), with the same common-normal
/// search: the sphere's support point is centre + r c.
class Ig2_Sphere_Superquadrics_SuperquadricsGeom : public GeomFunctor {
 public:
  explicit Ig2_Sphere_Superquadrics_SuperquadricsGeom(const Params& p);
  static Schema schema();
  bool go(const Scene& scene, Contact& c) const override;
  std::unique_ptr<IGeom> newGeom() const override { return std::make_unique<SuperquadricsGeom>(); }

  CommonNormalSolver solver;
};

}  // namespace sudodem

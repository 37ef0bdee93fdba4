// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>

#include "SuperquadricsGeom.hpp"

#include "sudodem/Functors.hpp"

namespace sudodem {

/// A wall (body 1, any PlaneShape) against a superquadric (body 2). The normal is
/// sense * e_axis, or for sense 0 towards the side of the particle's centre; the particle's
/// deepest point is its support point in -normal, depth its distance behind the plane.
class Ig2_Wall_Superquadrics_SuperquadricsGeom : public GeomFunctor {
 public:
  explicit Ig2_Wall_Superquadrics_SuperquadricsGeom(const Params& p) : GeomFunctor(p) {}
  static Schema schema() { return Component::baseSchema(); }
  bool go(const Scene& scene, Contact& c) const override;
  std::unique_ptr<IGeom> newGeom() const override { return std::make_unique<SuperquadricsGeom>(); }
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Functors.hpp"

namespace sudodem {

/// SuperquadricsLaw for contacts whose geometry is a sphere's ScGeom (Sphere-Sphere and
/// Wall-Sphere pairs of bodies with SuperquadricsMat): the same spring-dashpot-Coulomb law
/// with the same parameters, so a material behaves alike whatever shapes meet. Only the
/// geometry every IGeom carries (normal, contact point, depth) is read; the kinematics of
/// the step are computed here, and the previous normal (for turning the shear force with
/// the contact frame) is kept in the physics.
class Law2_ScGeom_SuperquadricsPhys_SuperquadricsLaw : public LawFunctor {
 public:
  explicit Law2_ScGeom_SuperquadricsPhys_SuperquadricsLaw(const Params& p) : LawFunctor(p) {}
  static Schema schema() { return Component::baseSchema(); }
  bool go(const Scene& scene, Contact& c) const override;
};

}  // namespace sudodem

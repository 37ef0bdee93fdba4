// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "SuperquadricsPhys.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/ScGeom.hpp"

namespace sudodem {

/// SuperquadricsLaw for contacts whose geometry is a sphere's ScGeom (Sphere-Sphere and
/// Wall-Sphere pairs of bodies with SuperquadricsMat): the same spring-dashpot-Coulomb law
/// with the same parameters, so a material behaves alike whatever shapes meet. Only the
/// normal, contact point and depth of the geometry are read; the kinematics of the step
/// are computed here as for a SuperquadricsGeom (not the sphere functors' own), and the
/// previous normal (for turning the shear force with the contact frame) is kept in the
/// physics.
class Law2_ScGeom_SuperquadricsPhys_SuperquadricsLaw final : public LawFor<ScGeom, SuperquadricsPhys> {
 public:
  static constexpr const char* kTypeName = "Law2_ScGeom_SuperquadricsPhys_SuperquadricsLaw";
  static constexpr const char* kTypeDoc =
      "SuperquadricsLaw for spheres with SuperquadricsMat (Sphere-Sphere and Wall-Sphere contacts, ScGeom): the "
      "same forces from the same parameters.";
  bool go(const Scene& scene, ScGeom& geom, SuperquadricsPhys& p, Contact& c) const override;
};

}  // namespace sudodem

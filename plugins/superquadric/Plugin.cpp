// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"

#include "Bo1_Superquadrics_Aabb.hpp"
#include "Ig2_Sphere_Superquadrics_SuperquadricsGeom.hpp"
#include "Ig2_Superquadrics_Superquadrics_SuperquadricsGeom.hpp"
#include "Ig2_Wall_Superquadrics_SuperquadricsGeom.hpp"
#include "Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys.hpp"
#include "Law2_ScGeom_SuperquadricsPhys_SuperquadricsLaw.hpp"
#include "Superquadrics.hpp"
#include "SuperquadricsLaw.hpp"
#include "SuperquadricsMat.hpp"

namespace {

void registerTypes(sudodem::Registrar& reg) {
  using namespace sudodem;
  reg.component<Superquadrics>(Kind::Shape, "Superquadrics",
                               "Superellipsoid with semi-axes rx, ry, rz and exponents eps1, eps2 in [0.1, 2]; "
                               "exact volume and inertia (Beta-function closed forms).");
  reg.component<SuperquadricsMat>(Kind::Material, "SuperquadricsMat",
                                  "SudoDEM's material for non-spherical particles: Kn, Ks, friction angle, "
                                  "viscous damping ratios betan, betas.");
  reg.boundFunctor<Bo1_Superquadrics_Aabb>("Bo1_Superquadrics_Aabb", "Superquadrics",
                                           "Exact (support-function) axis-aligned box of a turned superquadric.");
  reg.declareType("SuperquadricsGeom", {});
  reg.declareType("SuperquadricsPhys", {});
  reg.geomFunctor<Ig2_Superquadrics_Superquadrics_SuperquadricsGeom>(
      "Ig2_Superquadrics_Superquadrics_SuperquadricsGeom", "Superquadrics", "Superquadrics", "SuperquadricsGeom",
      "Common-normal contact of two superquadrics (Newton on the support functions, warm-started, with a "
      "certified fallback).");
  reg.geomFunctor<Ig2_Wall_Superquadrics_SuperquadricsGeom>(
      "Ig2_Wall_Superquadrics_SuperquadricsGeom", "Wall", "Superquadrics", "SuperquadricsGeom",
      "Contact of a wall and a superquadric (support point in -normal; sense 0: both sides).");
  reg.geomFunctor<Ig2_Sphere_Superquadrics_SuperquadricsGeom>(
      "Ig2_Sphere_Superquadrics_SuperquadricsGeom", "Sphere", "Superquadrics", "SuperquadricsGeom",
      "Contact of a sphere and a superquadric (the same common-normal search).");
  reg.physFunctor<Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys>(
      "Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys", "SuperquadricsMat", "SuperquadricsMat",
      "SuperquadricsPhys",
      "Harmonic-mean stiffnesses and the smaller friction angle; a wall contact takes the wall's material; "
      "the larger damping ratios.");
  reg.lawFunctor<SuperquadricsLaw>("SuperquadricsLaw", "SuperquadricsGeom", "SuperquadricsPhys",
                                   "Linear spring-dashpot-Coulomb law of SudoDEM for non-spherical particles.");
  // Sphere-Sphere and Wall-Sphere pairs give dem-basic's ScGeom; with SuperquadricsMat they
  // need the same law (ScGeom is dispatched by name: this plugin does not depend on it).
  reg.lawFunctor<Law2_ScGeom_SuperquadricsPhys_SuperquadricsLaw>(
      "Law2_ScGeom_SuperquadricsPhys_SuperquadricsLaw", "ScGeom", "SuperquadricsPhys",
      "SuperquadricsLaw for spheres with SuperquadricsMat (Sphere-Sphere and Wall-Sphere contacts, ScGeom): the "
      "same forces from the same parameters.");
}

}  // namespace

SUDODEM_PLUGIN("Superellipsoids (superquadrics): shape, material, contact detection and linear law", registerTypes)

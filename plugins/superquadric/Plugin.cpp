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
#include "sudodem/Registrar.hpp"

namespace {

void registerTypes(sudodem::Registrar& reg) {
  using namespace sudodem;
  reg.add<Superquadrics>();
  reg.add<SuperquadricsMat>();
  reg.add<Bo1_Superquadrics_Aabb>();
  reg.add<Ig2_Superquadrics_Superquadrics_SuperquadricsGeom>();
  reg.add<Ig2_Wall_Superquadrics_SuperquadricsGeom>();
  reg.add<Ig2_Sphere_Superquadrics_SuperquadricsGeom>();
  reg.add<Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys>();
  reg.add<SuperquadricsLaw>();
  // Sphere-Sphere and Wall-Sphere pairs give the SDK's ScGeom; with SuperquadricsMat they
  // need the same law (SuperquadricsGeom derives from ScGeom, so SuperquadricsLaw, the
  // nearer match, keeps the superquadric contacts).
  reg.add<Law2_ScGeom_SuperquadricsPhys_SuperquadricsLaw>();
}

}  // namespace

SUDODEM_PLUGIN("Superellipsoids (superquadrics): shape, material, contact detection and linear law", registerTypes)

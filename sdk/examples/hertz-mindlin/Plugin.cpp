// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"

#include "HertzMindlinMat.hpp"
#include "Ig2_Sphere_Sphere_HertzGeom.hpp"
#include "Ig2_Wall_Sphere_HertzGeom.hpp"
#include "Ip2_HertzMindlinMat_HertzMindlinMat_HertzMindlinPhys.hpp"
#include "Law2_HertzGeom_HertzMindlinPhys.hpp"

namespace {

void registerTypes(sudodem::Registrar& reg) {
  using namespace hertzmindlin;
  using sudodem::Kind;
  reg.component<HertzMindlinMat>(Kind::Material, "HertzMindlinMat",
                                 "Elastic-frictional material with true elastic constants (Young's modulus, "
                                 "Poisson's ratio) for Hertz-Mindlin contacts.");
  reg.declareType("HertzGeom", {});
  reg.declareType("HertzMindlinPhys", {});
  reg.geomFunctor<Ig2_Sphere_Sphere_HertzGeom>(
      "Ig2_Sphere_Sphere_HertzGeom", "Sphere", "Sphere", "HertzGeom",
      "Hertzian contact geometry of two spheres; R* = R1 R2/(R1 + R2), the contact lasts while they overlap.");
  reg.geomFunctor<Ig2_Wall_Sphere_HertzGeom>(
      "Ig2_Wall_Sphere_HertzGeom", "Wall", "Sphere", "HertzGeom",
      "Hertzian contact geometry of a wall and a sphere; R* = R (sense 0: both sides).");
  reg.physFunctor<Ip2_HertzMindlinMat_HertzMindlinMat_HertzMindlinPhys>(
      "Ip2_HertzMindlinMat_HertzMindlinMat_HertzMindlinPhys", "HertzMindlinMat", "HertzMindlinMat", "HertzMindlinPhys",
      "Effective moduli E* and G*, radius, mass, the smaller friction angle and the damping ratio of a "
      "Hertz-Mindlin contact.");
  reg.lawFunctor<Law2_HertzGeom_HertzMindlinPhys>(
      "Law2_HertzGeom_HertzMindlinPhys", "HertzGeom", "HertzMindlinPhys",
      "Hertz normal force (4/3) E* sqrt(R*) d^(3/2), incremental Mindlin shear with ks = 8 G* sqrt(R* d) capped "
      "by Coulomb friction, optional restitution damping; ends on separation.");
}

}  // namespace

SUDODEM_PLUGIN("Hertz-Mindlin contacts for spheres (the SDK's out-of-tree example)", registerTypes)

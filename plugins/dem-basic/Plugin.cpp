// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"

#include "Bo1_Sphere_Aabb.hpp"
#include "Bo1_Wall_Aabb.hpp"
#include "ForceResetter.hpp"
#include "FrictMat.hpp"
#include "Ig2_Sphere_Sphere_ScGeom.hpp"
#include "Ig2_Wall_Sphere_ScGeom.hpp"
#include "Ip2_FrictMat_FrictMat_FrictPhys.hpp"
#include "Ip2_RolFrictMat_RolFrictMat_RolFrictPhys.hpp"
#include "Law2_ScGeom_FrictPhys_CundallStrack.hpp"
#include "NewtonIntegrator.hpp"
#include "RolFrictMat.hpp"
#include "RollingResistanceLaw.hpp"
#include "Sphere.hpp"
#include "Wall.hpp"

namespace {

void registerTypes(sudodem::Registrar& reg) {
  using namespace sudodem;
  reg.component<Sphere>(Kind::Shape, "Sphere", "A sphere of given radius; inertia 2/5 m r^2.");
  reg.component<Wall>(Kind::Shape, "Wall",
                      "An infinite plane through the body's position, normal to a coordinate axis; fixed by default.");
  reg.component<FrictMat>(Kind::Material, "FrictMat",
                          "Elastic-frictional material (YADE): stiffness from Young's modulus and the radii.",
                          {"ElastMat"});
  reg.component<RolFrictMat>(Kind::Material, "RolFrictMat",
                             "SudoDEM's sphere material with explicit stiffnesses and rolling resistance.");
  reg.boundFunctor<Bo1_Sphere_Aabb>("Bo1_Sphere_Aabb", "Sphere", "Axis-aligned box of a sphere.");
  reg.boundFunctor<Bo1_Wall_Aabb>("Bo1_Wall_Aabb", "Wall", "Box of a wall: infinite except along its normal.");
  reg.declareType("ScGeom", {});
  reg.declareType("FrictPhys", {});
  reg.declareType("RolFrictPhys", {"FrictPhys"});
  reg.geomFunctor<Ig2_Sphere_Sphere_ScGeom>("Ig2_Sphere_Sphere_ScGeom", "Sphere", "Sphere", "ScGeom",
                                            "Contact geometry of two spheres.");
  reg.geomFunctor<Ig2_Wall_Sphere_ScGeom>("Ig2_Wall_Sphere_ScGeom", "Wall", "Sphere", "ScGeom",
                                          "Contact geometry of a wall and a sphere (sense 0: both sides).");
  reg.physFunctor<Ip2_FrictMat_FrictMat_FrictPhys>(
      "Ip2_FrictMat_FrictMat_FrictPhys", "FrictMat", "FrictMat", "FrictPhys",
      "kn = 2 Ea Ra Eb Rb/(Ea Ra + Eb Rb), ks likewise with E*poisson, friction = the smaller angle.");
  reg.physFunctor<Ip2_RolFrictMat_RolFrictMat_RolFrictPhys>(
      "Ip2_RolFrictMat_RolFrictMat_RolFrictPhys", "RolFrictMat", "RolFrictMat", "RolFrictPhys",
      "Harmonic-mean stiffnesses, the smaller friction angle, rolling and twisting stiffnesses and caps.");
  reg.lawFunctor<Law2_ScGeom_FrictPhys_CundallStrack>(
      "Law2_ScGeom_FrictPhys_CundallStrack", "ScGeom", "FrictPhys",
      "Linear normal spring, incremental shear spring capped by Coulomb friction; ends on separation.");
  reg.lawFunctor<RollingResistanceLaw>("RollingResistanceLaw", "ScGeom", "RolFrictPhys",
                                       "Cundall-Strack forces plus rolling and twisting resistance (SudoDEM).");
  reg.component<ForceResetter>(Kind::Engine, "ForceResetter", "Sets every body's force and torque to zero.");
  reg.component<NewtonIntegrator>(Kind::Engine, "NewtonIntegrator",
                                  "Leapfrog integration with SudoDEM's local damping; gravity; blocked DOFs; "
                                  "angular-momentum integration of aspherical bodies.");
}

}  // namespace

SUDODEM_PLUGIN("Spheres, walls, linear contact laws, force resetter and Newton integrator", registerTypes)

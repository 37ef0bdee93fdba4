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
#include "sudodem/Registrar.hpp"

namespace {

void registerTypes(sudodem::Registrar& reg) {
  using namespace sudodem;
  reg.add<Sphere>();
  reg.add<Wall>();
  reg.add<FrictMat>();
  reg.add<RolFrictMat>();
  reg.add<Bo1_Sphere_Aabb>();
  reg.add<Bo1_Wall_Aabb>();
  reg.add<Ig2_Sphere_Sphere_ScGeom>();
  reg.add<Ig2_Wall_Sphere_ScGeom>();
  reg.add<Ip2_FrictMat_FrictMat_FrictPhys>();
  reg.add<Ip2_RolFrictMat_RolFrictMat_RolFrictPhys>();
  reg.add<Law2_ScGeom_FrictPhys_CundallStrack>();
  reg.add<RollingResistanceLaw>();
  reg.add<ForceResetter>();
  reg.add<NewtonIntegrator>();
}

}  // namespace

SUDODEM_PLUGIN("Spheres, walls, linear contact laws, force resetter and Newton integrator", registerTypes)

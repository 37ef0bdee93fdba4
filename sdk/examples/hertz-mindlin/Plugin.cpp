// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"

#include "HertzMindlinMat.hpp"
#include "Ig2_Sphere_Sphere_HertzGeom.hpp"
#include "Ig2_Wall_Sphere_HertzGeom.hpp"
#include "Ip2_HertzMindlinMat_HertzMindlinMat_HertzMindlinPhys.hpp"
#include "Law2_HertzGeom_HertzMindlinPhys.hpp"
#include "sudodem/Registrar.hpp"

namespace {

void registerTypes(sudodem::Registrar& reg) {
  using namespace hertzmindlin;
  reg.add<HertzMindlinMat>();
  reg.add<Ig2_Sphere_Sphere_HertzGeom>();
  reg.add<Ig2_Wall_Sphere_HertzGeom>();
  reg.add<Ip2_HertzMindlinMat_HertzMindlinMat_HertzMindlinPhys>();
  reg.add<Law2_HertzGeom_HertzMindlinPhys>();
}

}  // namespace

SUDODEM_PLUGIN("Hertz-Mindlin contacts for spheres (the SDK's out-of-tree example)", registerTypes)

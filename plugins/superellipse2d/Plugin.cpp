// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"

#include "Bo1_Superellipse_Aabb.hpp"
#include "Disk.hpp"
#include "Ig2_Sphere_Superellipse_SuperellipseGeom.hpp"
#include "Ig2_Superellipse_Superellipse_SuperellipseGeom.hpp"
#include "Ig2_Wall_Superellipse_SuperellipseGeom.hpp"
#include "Ip2_SuperellipseMat_SuperellipseMat_SuperellipsePhys.hpp"
#include "Superellipse.hpp"
#include "SuperellipseLaw.hpp"
#include "SuperellipseMat.hpp"
#include "sudodem/Registrar.hpp"

namespace {

void registerTypes(sudodem::Registrar& reg) {
  using namespace sudodem;
  reg.add<Superellipse>();
  reg.add<Disk>();
  reg.add<Bo1_Superellipse_Aabb>();
  reg.add<Ig2_Superellipse_Superellipse_SuperellipseGeom>();
  reg.add<Ig2_Sphere_Superellipse_SuperellipseGeom>();
  reg.add<Ig2_Wall_Superellipse_SuperellipseGeom>();
  reg.add<SuperellipseMat>();
  reg.add<Ip2_SuperellipseMat_SuperellipseMat_SuperellipsePhys>();
  reg.add<SuperellipseLaw>();
}

}  // namespace

SUDODEM_PLUGIN("2D superellipses and disks (x-y plane): shapes, bounds, planar contacts, material, linear law",
               registerTypes)

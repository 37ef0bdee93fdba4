// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"

#include "Bo1_PolySuperellipsoid_Aabb.hpp"
#include "Ig2_ConvexShape_ConvexShape_PolySuperellipsoidGeom.hpp"
#include "Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom.hpp"
#include "Ig2_Sphere_PolySuperellipsoid_PolySuperellipsoidGeom.hpp"
#include "Ig2_Wall_PolySuperellipsoid_PolySuperellipsoidGeom.hpp"
#include "Ip2_PolySuperellipsoidMat_PolySuperellipsoidMat_PolySuperellipsoidPhys.hpp"
#include "PolySuperellipsoid.hpp"
#include "PolySuperellipsoidLaw.hpp"
#include "PolySuperellipsoidMat.hpp"
#include "sudodem/Registrar.hpp"

namespace {

void registerTypes(sudodem::Registrar& reg) {
  using namespace sudodem;
  reg.add<PolySuperellipsoid>();
  reg.add<Bo1_PolySuperellipsoid_Aabb>();
  reg.add<Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom>();
  reg.add<Ig2_Sphere_PolySuperellipsoid_PolySuperellipsoidGeom>();
  reg.add<Ig2_ConvexShape_ConvexShape_PolySuperellipsoidGeom>();
  reg.add<PolySuperellipsoidMat>();
  reg.add<Ip2_PolySuperellipsoidMat_PolySuperellipsoidMat_PolySuperellipsoidPhys>();
  reg.add<PolySuperellipsoidLaw>();
  reg.add<Ig2_Wall_PolySuperellipsoid_PolySuperellipsoidGeom>();
}

}  // namespace

SUDODEM_PLUGIN(
    "Poly-superellipsoids (eight superellipsoid octants): shape, bounds, material, wall contacts, linear law",
    registerTypes)

// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"

#include "Bo1_GJKParticle_Aabb.hpp"
#include "GJKCone.hpp"
#include "GJKCuboid.hpp"
#include "GJKCylinder.hpp"
#include "GJKPolyhedron.hpp"
#include "GJKSphere.hpp"
#include "sudodem/Registrar.hpp"

namespace {

void registerShapes(sudodem::Registrar& reg) {
  using namespace sudodem;
  reg.add<GJKSphere>();
  reg.add<GJKPolyhedron>();
  reg.add<GJKCone>();
  reg.add<GJKCylinder>();
  reg.add<GJKCuboid>();
  reg.add<Bo1_GJKParticle_Aabb>();
}

void registerTypes(sudodem::Registrar& reg) {
  registerShapes(reg);
  // The contact functors, material and law register here.
}

}  // namespace

SUDODEM_PLUGIN("Convex GJK particles (sphere, polyhedron, cone, cylinder, cuboid cores rounded by a margin)",
               registerTypes)

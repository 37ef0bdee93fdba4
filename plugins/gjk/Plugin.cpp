// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"

#include "Bo1_GJKParticle_Aabb.hpp"
#include "GJKCone.hpp"
#include "GJKCuboid.hpp"
#include "GJKCylinder.hpp"
#include "GJKParticleLaw.hpp"
#include "GJKParticleMat.hpp"
#include "GJKPolyhedron.hpp"
#include "GJKSphere.hpp"
#include "Ig2_GJKParticle_ConvexShape_GJKParticleGeom.hpp"
#include "Ig2_GJKParticle_GJKParticle_GJKParticleGeom.hpp"
#include "Ig2_Wall_GJKParticle_GJKParticleGeom.hpp"
#include "Ip2_GJKParticleMat_GJKParticleMat_GJKParticlePhys.hpp"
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

void registerContacts(sudodem::Registrar& reg) {
  using namespace sudodem;
  reg.add<GJKParticleMat>();
  reg.add<Ig2_GJKParticle_GJKParticle_GJKParticleGeom>();
  reg.add<Ig2_Wall_GJKParticle_GJKParticleGeom>();
  // Any other plugin's convex shape (superellipsoids, spheres); for two GJK particles the
  // functor above is nearer in dispatch.
  reg.add<Ig2_GJKParticle_ConvexShape_GJKParticleGeom>();
  // Typed on the SDK's LinearContactMat: also a GJKParticleMat with a SuperquadricsMat.
  reg.add<Ip2_GJKParticleMat_GJKParticleMat_GJKParticlePhys>();
  reg.add<GJKParticleLaw>();
}

void registerTypes(sudodem::Registrar& reg) {
  registerShapes(reg);
  registerContacts(reg);
}

}  // namespace

SUDODEM_PLUGIN(
    "Convex GJK particles (sphere, polyhedron, cone, cylinder, cuboid cores rounded by a margin): "
    "shapes, material, GJK/EPA contacts, linear law",
    registerTypes)

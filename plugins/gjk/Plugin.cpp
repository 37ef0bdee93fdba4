// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"

#include "GJKParticleLaw.hpp"
#include "GJKParticleMat.hpp"
#include "Ig2_GJKParticle_ConvexShape_GJKParticleGeom.hpp"
#include "Ig2_GJKParticle_GJKParticle_GJKParticleGeom.hpp"
#include "Ig2_Wall_GJKParticle_GJKParticleGeom.hpp"
#include "Ip2_GJKParticleMat_GJKParticleMat_GJKParticlePhys.hpp"
#include "sudodem/Registrar.hpp"

namespace {

void registerTypes(sudodem::Registrar& reg) {
  using namespace sudodem;
  reg.add<GJKParticleMat>();
  reg.add<Ig2_GJKParticle_GJKParticle_GJKParticleGeom>();
  reg.add<Ig2_Wall_GJKParticle_GJKParticleGeom>();
  reg.add<Ig2_GJKParticle_ConvexShape_GJKParticleGeom>();
  reg.add<Ip2_GJKParticleMat_GJKParticleMat_GJKParticlePhys>();
  reg.add<GJKParticleLaw>();
}

}  // namespace

SUDODEM_PLUGIN("GJK particles (rounded convex cores): shapes, material, GJK/EPA contact detection and linear law",
               registerTypes)

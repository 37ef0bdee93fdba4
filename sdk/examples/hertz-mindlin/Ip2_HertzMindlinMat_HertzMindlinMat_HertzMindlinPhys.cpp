// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ip2_HertzMindlinMat_HertzMindlinMat_HertzMindlinPhys.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "HertzGeom.hpp"
#include "HertzMindlinMat.hpp"
#include "HertzMindlinPhys.hpp"

// A build of the plugin with another stiffness, for regression tools to find (sudodem-compare
// --a/--b is tested on a build with 1.01): scales E*, hence kn and the normal force.
#ifndef HERTZ_MINDLIN_STIFFNESS_SCALE
#define HERTZ_MINDLIN_STIFFNESS_SCALE 1.0
#endif

namespace hertzmindlin {

using namespace sudodem;

Ip2_HertzMindlinMat_HertzMindlinMat_HertzMindlinPhys::Ip2_HertzMindlinMat_HertzMindlinMat_HertzMindlinPhys(
    const Params& p)
    : PhysFunctor(p), restitution(p.real("restitution")) {}

Schema Ip2_HertzMindlinMat_HertzMindlinMat_HertzMindlinPhys::schema() {
  Schema s = Component::baseSchema();
  s.real("restitution", 1.0,
         "normal coefficient of restitution the viscous damping aims at; 1: no damping (elastic contacts)")
      .range(0, 1)
      .min(0, true);
  return s;
}

void Ip2_HertzMindlinMat_HertzMindlinMat_HertzMindlinPhys::go(const Scene& scene, const Material& m1,
                                                              const Material& m2, Contact& c) const {
  const auto& a = static_cast<const HertzMindlinMat&>(m1);
  const auto& b = static_cast<const HertzMindlinMat&>(m2);
  const auto& g = static_cast<const HertzGeom&>(*c.geom);
  auto phys = std::make_unique<HertzMindlinPhys>();
  phys->effectiveYoung =
      HERTZ_MINDLIN_STIFFNESS_SCALE / ((1 - a.poisson * a.poisson) / a.young + (1 - b.poisson * b.poisson) / b.young);
  phys->effectiveShear =
      1.0 / (2 * (2 - a.poisson) * (1 + a.poisson) / a.young + 2 * (2 - b.poisson) * (1 + b.poisson) / b.young);
  phys->effectiveRadius = g.effectiveRadius;
  phys->tangensOfFrictionAngle = std::tan(std::min(a.frictionAngle, b.frictionAngle));

  // The effective mass: a fixed body (a wall) counts as infinitely heavy.
  const BodyStore& bodies = scene.bodies;
  const bool fixed1 = bodies.isFixed(c.id1), fixed2 = bodies.isFixed(c.id2);
  const Real mass1 = bodies.mass[static_cast<std::size_t>(c.id1)];
  const Real mass2 = bodies.mass[static_cast<std::size_t>(c.id2)];
  if (fixed1 && !fixed2) {
    phys->effectiveMass = mass2;
  } else if (fixed2 && !fixed1) {
    phys->effectiveMass = mass1;
  } else {
    phys->effectiveMass = mass1 + mass2 > 0 ? mass1 * mass2 / (mass1 + mass2) : 0;
  }
  // beta = -ln e / sqrt(ln^2 e + pi^2) (Tsuji et al. 1992, as in LIGGGHTS' hertz model).
  if (restitution < 1) {
    const Real lnE = std::log(restitution);
    phys->dampingRatio = -lnE / std::sqrt(lnE * lnE + std::numbers::pi * std::numbers::pi);
  }
  c.phys = std::move(phys);
}

}  // namespace hertzmindlin

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "HertzGeom.hpp"
#include "HertzMindlinMat.hpp"
#include "HertzMindlinPhys.hpp"
#include "sudodem/Functors.hpp"

// A build of the plugin with another stiffness, for regression tools to find (sudodem-compare
// --a/--b is tested on a build with 1.01): scales E*, hence kn and the normal force.
#ifndef HERTZ_MINDLIN_STIFFNESS_SCALE
#define HERTZ_MINDLIN_STIFFNESS_SCALE 1.0
#endif

namespace hertzmindlin {

/// Builds the HertzMindlinPhys of a contact from the two materials: effective Young's and
/// shear moduli (the law takes the effective radius from the geometry), the effective mass of the pair, the
/// smaller friction angle and the damping ratio for the requested restitution.
class Ip2_HertzMindlinMat_HertzMindlinMat_HertzMindlinPhys final
    : public Ip2For<HertzMindlinMat, HertzMindlinMat, HertzMindlinPhys> {
 public:
  static constexpr const char* kTypeName = "Ip2_HertzMindlinMat_HertzMindlinMat_HertzMindlinPhys";
  static constexpr const char* kTypeDoc =
      "Effective moduli E* and G*, radius, mass, the smaller friction angle and the damping ratio of a "
      "Hertz-Mindlin contact.";
  static void declare(Declaration<Ip2_HertzMindlinMat_HertzMindlinMat_HertzMindlinPhys>& d) {
    d.real("restitution", &Ip2_HertzMindlinMat_HertzMindlinMat_HertzMindlinPhys::restitution, 1.0,
           "normal coefficient of restitution the viscous damping aims at; 1: no damping (elastic contacts)")
        .range(0, 1)
        .min(0, true);
  }

  void go(const Scene& scene, const HertzMindlinMat& a, const HertzMindlinMat& b, const Contact& c,
          HertzMindlinPhys& phys) const override {
    phys.effectiveYoung =
        HERTZ_MINDLIN_STIFFNESS_SCALE / ((1 - a.poisson * a.poisson) / a.young + (1 - b.poisson * b.poisson) / b.young);
    phys.effectiveShear =
        1.0 / (2 * (2 - a.poisson) * (1 + a.poisson) / a.young + 2 * (2 - b.poisson) * (1 + b.poisson) / b.young);
    phys.tangensOfFrictionAngle = std::tan(std::min(a.frictionAngle, b.frictionAngle));
    // The effective mass: a fixed body (a wall) counts as infinitely heavy.
    const auto& bodies = scene.bodies;
    const bool fixed1 = bodies.isFixed(c.id1), fixed2 = bodies.isFixed(c.id2);
    const Real m1 = bodies.mass[static_cast<std::size_t>(c.id1)], m2 = bodies.mass[static_cast<std::size_t>(c.id2)];
    if (fixed1 && !fixed2)
      phys.effectiveMass = m2;
    else if (fixed2 && !fixed1)
      phys.effectiveMass = m1;
    else
      phys.effectiveMass = m1 + m2 > 0 ? m1 * m2 / (m1 + m2) : 0;
    // beta = -ln e / sqrt(ln^2 e + pi^2) (Tsuji et al. 1992, as in LIGGGHTS' hertz model).
    if (restitution < 1) {
      const Real lnE = std::log(restitution);
      phys.dampingRatio = -lnE / std::sqrt(lnE * lnE + std::numbers::pi * std::numbers::pi);
    }
  }

  Real restitution = 1;
};

}  // namespace hertzmindlin

// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ip2_RolFrictMat_RolFrictMat_RolFrictPhys.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "RolFrictMat.hpp"
#include "RolFrictPhys.hpp"
#include "ScGeom.hpp"

namespace sudodem {

namespace {
// Twice the series stiffness; zero (not NaN) when both are zero.
Real harmonic(Real a, Real b) { return a + b > 0 ? 2 * a * b / (a + b) : 0; }
}  // namespace

void Ip2_RolFrictMat_RolFrictMat_RolFrictPhys::go(const Scene&, const Material& m1, const Material& m2,
                                                  Contact& c) const {
  const auto& a = static_cast<const RolFrictMat&>(m1);
  const auto& b = static_cast<const RolFrictMat&>(m2);
  const auto& g = static_cast<const ScGeom&>(*c.geom);
  auto phys = std::make_unique<RolFrictPhys>();
  phys->kn = harmonic(a.Kn, b.Kn);
  phys->ks = harmonic(a.Ks, b.Ks);
  phys->tangensOfFrictionAngle = std::tan(std::min(a.frictionAngle, b.frictionAngle));
  const Real Da = g.radius1, Db = g.radius2;
  const Real alphaKr = harmonic(a.alphaKr, b.alphaKr);
  const Real alphaKtw = (a.alphaKtw != 0 && b.alphaKtw != 0) ? harmonic(a.alphaKtw, b.alphaKtw) : 0;
  phys->kr = 0.25 * Da * Db * phys->kn * alphaKr * alphaKr;
  phys->ktw = 0.5 * Da * Db * phys->ks * alphaKtw * alphaKtw;
  phys->maxRollPl = 0.25 * alphaKr * std::min(a.etaRoll * Da, b.etaRoll * Db);
  phys->maxTwistPl = 0.65 * phys->tangensOfFrictionAngle * alphaKr * std::min(Da, Db);
  c.phys = std::move(phys);
}

}  // namespace sudodem

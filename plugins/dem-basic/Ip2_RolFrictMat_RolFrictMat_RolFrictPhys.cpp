// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ip2_RolFrictMat_RolFrictMat_RolFrictPhys.hpp"

#include <algorithm>
#include <cmath>

namespace sudodem {

namespace {
// Twice the series stiffness; zero (not NaN) when both are zero.
Real harmonic(Real a, Real b) { return a + b > 0 ? 2 * a * b / (a + b) : 0; }
}  // namespace

void Ip2_RolFrictMat_RolFrictMat_RolFrictPhys::go(const Scene&, const RolFrictMat& a, const RolFrictMat& b,
                                                  const Contact& c, RolFrictPhys& p) const {
  Real Da = 0, Db = 0;
  c.geom->referenceRadii(Da, Db);
  p.kn = harmonic(a.Kn, b.Kn);
  p.ks = harmonic(a.Ks, b.Ks);
  p.tangensOfFrictionAngle = std::tan(std::min(a.frictionAngle, b.frictionAngle));
  const Real alphaKr = harmonic(a.alphaKr, b.alphaKr);
  const Real alphaKtw = (a.alphaKtw != 0 && b.alphaKtw != 0) ? harmonic(a.alphaKtw, b.alphaKtw) : 0;
  p.kr = 0.25 * Da * Db * p.kn * alphaKr * alphaKr;
  p.ktw = 0.5 * Da * Db * p.ks * alphaKtw * alphaKtw;
  p.maxRollPl = 0.25 * alphaKr * std::min(a.etaRoll * Da, b.etaRoll * Db);
  p.maxTwistPl = 0.65 * p.tangensOfFrictionAngle * alphaKr * std::min(Da, Db);
}

}  // namespace sudodem

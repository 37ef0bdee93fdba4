// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ip2_FrictMat_FrictMat_FrictPhys.hpp"

#include <algorithm>
#include <cmath>

namespace sudodem {

void Ip2_FrictMat_FrictMat_FrictPhys::go(const Scene&, const FrictMat& a, const FrictMat& b, const Contact& c,
                                         FrictPhys& phys) const {
  Real ra = 0, rb = 0;
  c.geom->referenceRadii(ra, rb);
  // Springs of each body in series, each with stiffness E R (YADE's rule).
  const Real ka = a.young * ra, kb = b.young * rb;
  phys.kn = ka + kb > 0 ? 2 * ka * kb / (ka + kb) : 0;
  const Real sa = ka * a.poisson, sb = kb * b.poisson;
  phys.ks = sa + sb > 0 ? 2 * sa * sb / (sa + sb) : 0;
  phys.tangensOfFrictionAngle = std::tan(std::min(a.frictionAngle, b.frictionAngle));
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ip2_FrictMat_FrictMat_FrictPhys.hpp"

#include "sudodem/Log.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>

namespace sudodem {

void Ip2_FrictMat_FrictMat_FrictPhys::go(const Scene&, const FrictMat& a, const FrictMat& b, const Contact& c,
                                         FrictPhys& phys) const {
  Real ra = 0, rb = 0;
  if (!c.geom->referenceRadii(ra, rb)) {
    // A stiffness from E R needs the radii: without them the contact has no stiffness, and
    // the bodies pass through each other. Said once (this runs inside the parallel loop).
    static std::once_flag once;
    std::call_once(once, [&] {
      log::warn("Ip2_FrictMat_FrictMat_FrictPhys: contact (" + std::to_string(c.id1) + ", " + std::to_string(c.id2) +
                ") has no reference radii, so its stiffness is zero (FrictMat is for spheres and walls; give other "
                "shapes a material with explicit stiffnesses, such as SuperquadricsMat)");
    });
  }
  // Springs of each body in series, each with stiffness E R (YADE's rule).
  const Real ka = a.young * ra, kb = b.young * rb;
  phys.kn = ka + kb > 0 ? 2 * ka * kb / (ka + kb) : 0;
  const Real sa = ka * a.poisson, sb = kb * b.poisson;
  phys.ks = sa + sb > 0 ? 2 * sa * sb / (sa + sb) : 0;
  phys.tangensOfFrictionAngle = std::tan(std::min(a.frictionAngle, b.frictionAngle));
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ip2_FrictMat_FrictMat_FrictPhys.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "FrictMat.hpp"
#include "FrictPhys.hpp"
#include "ScGeom.hpp"

namespace sudodem {

void Ip2_FrictMat_FrictMat_FrictPhys::go(const Scene&, const Material& m1, const Material& m2, Contact& c) const {
  const auto& a = static_cast<const FrictMat&>(m1);
  const auto& b = static_cast<const FrictMat&>(m2);
  const auto& g = static_cast<const ScGeom&>(*c.geom);
  auto phys = std::make_unique<FrictPhys>();
  // Springs of each body in series, each with stiffness E R (YADE's rule).
  const Real ka = a.young * g.radius1, kb = b.young * g.radius2;
  phys->kn = ka + kb > 0 ? 2 * ka * kb / (ka + kb) : 0;
  const Real sa = ka * a.poisson, sb = kb * b.poisson;
  phys->ks = sa + sb > 0 ? 2 * sa * sb / (sa + sb) : 0;
  phys->tangensOfFrictionAngle = std::tan(std::min(a.frictionAngle, b.frictionAngle));
  c.phys = std::move(phys);
}

}  // namespace sudodem

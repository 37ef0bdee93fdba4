// SPDX-License-Identifier: GPL-3.0-or-later
#include "HertzMindlinPhys.hpp"

#include <cmath>

namespace hertzmindlin {

using namespace sudodem;

Real HertzMindlinPhys::normalElasticForce(Real depth) const {
  return 4.0 / 3.0 * effectiveYoung * std::sqrt(effectiveRadius) * depth * std::sqrt(depth);
}

void HertzMindlinPhys::updateStiffness(Real depth) {
  const Real a = std::sqrt(effectiveRadius * depth);  // contact radius
  kn = 2 * effectiveYoung * a;
  ks = 8 * effectiveShear * a;
}

}  // namespace hertzmindlin

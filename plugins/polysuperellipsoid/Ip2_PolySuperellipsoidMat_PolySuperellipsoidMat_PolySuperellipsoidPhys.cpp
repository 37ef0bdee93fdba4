// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ip2_PolySuperellipsoidMat_PolySuperellipsoidMat_PolySuperellipsoidPhys.hpp"

#include "sudodem/LinearContactRule.hpp"

namespace sudodem {

void Ip2_PolySuperellipsoidMat_PolySuperellipsoidMat_PolySuperellipsoidPhys::go(const Scene& scene,
                                                                                const PolySuperellipsoidMat& m1,
                                                                                const PolySuperellipsoidMat& m2,
                                                                                const Contact& c,
                                                                                PolySuperellipsoidPhys& phys) const {
  linearContactRule(scene, m1, m2, c, phys);
}

}  // namespace sudodem

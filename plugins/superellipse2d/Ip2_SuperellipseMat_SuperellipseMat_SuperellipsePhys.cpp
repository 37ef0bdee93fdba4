// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ip2_SuperellipseMat_SuperellipseMat_SuperellipsePhys.hpp"

#include "sudodem/LinearContactRule.hpp"

namespace sudodem {

void Ip2_SuperellipseMat_SuperellipseMat_SuperellipsePhys::go(const Scene& scene, const SuperellipseMat& m1,
                                                              const SuperellipseMat& m2, const Contact& c,
                                                              SuperellipsePhys& phys) const {
  linearContactRule(scene, m1, m2, c, phys);
}

}  // namespace sudodem

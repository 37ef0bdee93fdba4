// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys.hpp"

#include "sudodem/LinearContactRule.hpp"

namespace sudodem {

void Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys::go(const Scene& scene, const SuperquadricsMat& m1,
                                                                 const SuperquadricsMat& m2, const Contact& c,
                                                                 SuperquadricsPhys& phys) const {
  linearContactRule(scene, m1, m2, c, phys);
}

}  // namespace sudodem

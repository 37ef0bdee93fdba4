// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ip2_GJKParticleMat_GJKParticleMat_GJKParticlePhys.hpp"

#include "sudodem/LinearContactRule.hpp"

namespace sudodem {

void Ip2_GJKParticleMat_GJKParticleMat_GJKParticlePhys::go(const Scene& scene, const LinearContactMat& m1,
                                                           const LinearContactMat& m2, const Contact& c,
                                                           GJKParticlePhys& phys) const {
  linearContactRule(scene, m1, m2, c, phys);
}

}  // namespace sudodem

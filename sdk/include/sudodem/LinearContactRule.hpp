// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "sudodem/Contact.hpp"
#include "sudodem/LinearContactMat.hpp"
#include "sudodem/LinearContactPhys.hpp"
#include "sudodem/PlaneShape.hpp"
#include "sudodem/Scene.hpp"

namespace sudodem {

/// SudoDEM's Ip2 rule for LinearContactMat pairs (Ip2_SuperquadricsMat_..., Ip2_GJKParticleMat_...):
/// particle-particle takes the harmonic means of Kn and Ks (2 a b/(a + b); 0 when both are
/// 0) and the smaller friction angle; a contact with a wall (a PlaneShape, recognised by its
/// shape, not by its body id) takes the wall's material alone; the damping ratios are the
/// larger of the two either way. m1 and m2 are the materials in the functor's order, which
/// the kernel may have swapped: they are put in body order first (by address: the same
/// object serves both bodies when they share a material), so the wall rule and the rounding
/// of the means do not depend on how the pair was dispatched.
inline void linearContactRule(const Scene& scene, const LinearContactMat& m1, const LinearContactMat& m2,
                              const Contact& c, LinearContactPhys& phys) {
  const auto harmonic = [](Real x, Real y) { return x + y > 0 ? 2 * x * y / (x + y) : 0; };
  const auto isWall = [&](BodyId id) { return PlaneShape::is(*scene.bodies.shape[static_cast<std::size_t>(id)]); };
  const bool inOrder = &m1 == &scene.materialOf(c.id1);
  const LinearContactMat& a = inOrder ? m1 : m2;
  const LinearContactMat& b = inOrder ? m2 : m1;
  const bool wall1 = isWall(c.id1), wall2 = isWall(c.id2);
  if (wall1 != wall2) {
    const LinearContactMat& w = wall1 ? a : b;
    phys.kn = w.Kn;
    phys.ks = w.Ks;
    phys.tangensOfFrictionAngle = std::tan(w.frictionAngle);
  } else {
    phys.kn = harmonic(a.Kn, b.Kn);
    phys.ks = harmonic(a.Ks, b.Ks);
    phys.tangensOfFrictionAngle = std::tan(std::min(a.frictionAngle, b.frictionAngle));
  }
  phys.betan = std::max(a.betan, b.betan);
  phys.betas = std::max(a.betas, b.betas);
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys.hpp"

#include <algorithm>
#include <cmath>

#include "sudodem/PlaneShape.hpp"

namespace sudodem {

namespace {
inline Real harmonic(Real a, Real b) { return a + b > 0 ? 2 * a * b / (a + b) : 0; }
inline bool isWall(const Scene& scene, BodyId id) {
  return PlaneShape::is(*scene.bodies.shape[static_cast<std::size_t>(id)]);
}
}  // namespace

void Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys::go(const Scene& scene, const SuperquadricsMat& m1,
                                                                 const SuperquadricsMat& m2, const Contact& c,
                                                                 SuperquadricsPhys& phys) const {
  // The materials are taken by body (not in the functor's argument order), so the wall
  // rule and the rounding of the means do not depend on how the pair was dispatched: m1 is
  // body 1's material unless the kernel swapped them (the same object serves both bodies
  // when they share a material).
  const bool inOrder = &m1 == &scene.materialOf(c.id1);
  const SuperquadricsMat& a = inOrder ? m1 : m2;
  const SuperquadricsMat& b = inOrder ? m2 : m1;
  const bool wall1 = isWall(scene, c.id1), wall2 = isWall(scene, c.id2);
  if (wall1 != wall2) {
    const SuperquadricsMat& w = wall1 ? a : b;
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

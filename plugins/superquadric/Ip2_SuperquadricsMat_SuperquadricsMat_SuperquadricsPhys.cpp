// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "SuperquadricsMat.hpp"
#include "SuperquadricsPhys.hpp"

namespace sudodem {

namespace {
inline Real harmonic(Real a, Real b) { return a + b > 0 ? 2 * a * b / (a + b) : 0; }
inline bool unbounded(const Scene& scene, BodyId id) {
  return !std::isfinite(scene.bodies.shape[static_cast<std::size_t>(id)]->boundingRadius());
}
}  // namespace

void Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys::go(const Scene& scene, const Material&, const Material&,
                                                                 Contact& c) const {
  // The materials are taken by body (not in the functor's argument order), so the wall
  // rule does not depend on how the pair was dispatched.
  const auto& a = static_cast<const SuperquadricsMat&>(scene.materialOf(c.id1));
  const auto& b = static_cast<const SuperquadricsMat&>(scene.materialOf(c.id2));
  auto phys = std::make_unique<SuperquadricsPhys>();
  const bool wall1 = unbounded(scene, c.id1), wall2 = unbounded(scene, c.id2);
  if (wall1 != wall2) {
    const SuperquadricsMat& w = wall1 ? a : b;
    phys->kn = w.Kn;
    phys->ks = w.Ks;
    phys->tangensOfFrictionAngle = std::tan(w.frictionAngle);
  } else {
    phys->kn = harmonic(a.Kn, b.Kn);
    phys->ks = harmonic(a.Ks, b.Ks);
    phys->tangensOfFrictionAngle = std::tan(std::min(a.frictionAngle, b.frictionAngle));
  }
  phys->betan = std::max(a.betan, b.betan);
  phys->betas = std::max(a.betas, b.betas);
  c.phys = std::move(phys);
}

}  // namespace sudodem

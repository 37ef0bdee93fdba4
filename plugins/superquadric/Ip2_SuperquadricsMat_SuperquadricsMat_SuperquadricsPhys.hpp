// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>

#include "SuperquadricsPhys.hpp"

#include "sudodem/Functors.hpp"

namespace sudodem {

/// Particle-particle: harmonic-mean stiffnesses, the smaller friction angle. A contact with
/// an unbounded shape (a wall, recognised by its infinite bounding radius, not by its body
/// id) takes the wall's material alone. Damping ratios: the larger of the two.
class Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys : public PhysFunctor {
 public:
  explicit Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys(const Params& p) : PhysFunctor(p) {}
  static Schema schema() { return Component::baseSchema(); }
  void go(const Scene& scene, const Material& m1, const Material& m2, Contact& c) const override;
  std::unique_ptr<IPhys> newPhys() const override { return std::make_unique<SuperquadricsPhys>(); }
};

}  // namespace sudodem

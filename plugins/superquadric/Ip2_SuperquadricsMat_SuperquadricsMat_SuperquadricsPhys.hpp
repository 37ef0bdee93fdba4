// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "SuperquadricsMat.hpp"
#include "SuperquadricsPhys.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

/// SudoDEM's rule, the SDK's linearContactRule (sudodem/LinearContactRule.hpp):
/// particle-particle: harmonic-mean stiffnesses, the smaller friction angle. A contact with
/// a wall (a PlaneShape, recognised by its shape, not by its body id) takes the wall's
/// material alone. Damping ratios: the larger of the two.
class Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys final
    : public Ip2For<SuperquadricsMat, SuperquadricsMat, SuperquadricsPhys> {
 public:
  static constexpr const char* kTypeName = "Ip2_SuperquadricsMat_SuperquadricsMat_SuperquadricsPhys";
  static constexpr const char* kTypeDoc =
      "Harmonic-mean stiffnesses and the smaller friction angle; a wall contact takes the wall's material; "
      "the larger damping ratios.";
  void go(const Scene& scene, const SuperquadricsMat& m1, const SuperquadricsMat& m2, const Contact& c,
          SuperquadricsPhys& phys) const override;
};

}  // namespace sudodem

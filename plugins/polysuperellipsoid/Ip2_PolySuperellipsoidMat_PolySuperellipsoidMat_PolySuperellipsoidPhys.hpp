// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "PolySuperellipsoidMat.hpp"
#include "PolySuperellipsoidPhys.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

/// SudoDEM's rule, the SDK's linearContactRule (sudodem/LinearContactRule.hpp):
/// harmonic-mean stiffnesses and the smaller friction angle; a contact with a wall (a
/// PlaneShape, recognised by its shape) takes the wall's material alone; the larger damping
/// ratios. Typed on PolySuperellipsoidMat (not on the SDK's LinearContactMat, which the gjk
/// plugin's functor takes): with both plugins loaded, each family keeps its own physics.
class Ip2_PolySuperellipsoidMat_PolySuperellipsoidMat_PolySuperellipsoidPhys final
    : public Ip2For<PolySuperellipsoidMat, PolySuperellipsoidMat, PolySuperellipsoidPhys> {
 public:
  static constexpr const char* kTypeName = "Ip2_PolySuperellipsoidMat_PolySuperellipsoidMat_PolySuperellipsoidPhys";
  static constexpr const char* kTypeDoc =
      "Harmonic-mean stiffnesses and the smaller friction angle; a wall contact takes the wall's material; the "
      "larger damping ratios.";
  void go(const Scene& scene, const PolySuperellipsoidMat& m1, const PolySuperellipsoidMat& m2, const Contact& c,
          PolySuperellipsoidPhys& phys) const override;
};

}  // namespace sudodem

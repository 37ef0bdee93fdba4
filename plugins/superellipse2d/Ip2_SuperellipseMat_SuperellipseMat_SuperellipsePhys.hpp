// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "SuperellipseMat.hpp"
#include "SuperellipsePhys.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

/// SudoDEM's rule, the SDK's linearContactRule (sudodem/LinearContactRule.hpp):
/// harmonic-mean stiffnesses and the smaller friction angle; a contact with a wall (a
/// PlaneShape) takes the wall's material alone; the larger damping ratios. Typed on
/// SuperellipseMat, so that with other plugins loaded each family keeps its own physics.
class Ip2_SuperellipseMat_SuperellipseMat_SuperellipsePhys final
    : public Ip2For<SuperellipseMat, SuperellipseMat, SuperellipsePhys> {
 public:
  static constexpr const char* kTypeName = "Ip2_SuperellipseMat_SuperellipseMat_SuperellipsePhys";
  static constexpr const char* kTypeDoc =
      "Harmonic-mean stiffnesses and the smaller friction angle; a wall contact takes the wall's material; the "
      "larger damping ratios.";
  void go(const Scene& scene, const SuperellipseMat& m1, const SuperellipseMat& m2, const Contact& c,
          SuperellipsePhys& phys) const override;
};

}  // namespace sudodem

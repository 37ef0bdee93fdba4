// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "RolFrictMat.hpp"
#include "RolFrictPhys.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

class Ip2_RolFrictMat_RolFrictMat_RolFrictPhys final : public Ip2For<RolFrictMat, RolFrictMat, RolFrictPhys> {
 public:
  static constexpr const char* kTypeName = "Ip2_RolFrictMat_RolFrictMat_RolFrictPhys";
  static constexpr const char* kTypeDoc =
      "Harmonic-mean stiffnesses, the smaller friction angle, rolling and twisting stiffnesses and caps.";
  void go(const Scene& scene, const RolFrictMat& a, const RolFrictMat& b, const Contact& c,
          RolFrictPhys& phys) const override;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "FrictMat.hpp"
#include "sudodem/FrictPhys.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

class Ip2_FrictMat_FrictMat_FrictPhys final : public Ip2For<FrictMat, FrictMat, FrictPhys> {
 public:
  static constexpr const char* kTypeName = "Ip2_FrictMat_FrictMat_FrictPhys";
  static constexpr const char* kTypeDoc =
      "kn = 2 Ea Ra Eb Rb/(Ea Ra + Eb Rb), ks likewise with E*poisson, friction = the smaller angle.";
  void go(const Scene& scene, const FrictMat& a, const FrictMat& b, const Contact& c, FrictPhys& phys) const override;
};

}  // namespace sudodem

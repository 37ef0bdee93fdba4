// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>

#include "FrictPhys.hpp"

#include "sudodem/Functors.hpp"

namespace sudodem {

class Ip2_FrictMat_FrictMat_FrictPhys : public PhysFunctor {
 public:
  explicit Ip2_FrictMat_FrictMat_FrictPhys(const Params& p) : PhysFunctor(p) {}
  static Schema schema() { return Component::baseSchema(); }
  void go(const Scene& scene, const Material& m1, const Material& m2, Contact& c) const override;
  std::unique_ptr<IPhys> newPhys() const override { return std::make_unique<FrictPhys>(); }
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>

#include "RolFrictPhys.hpp"

#include "sudodem/Functors.hpp"

namespace sudodem {

class Ip2_RolFrictMat_RolFrictMat_RolFrictPhys : public PhysFunctor {
 public:
  explicit Ip2_RolFrictMat_RolFrictMat_RolFrictPhys(const Params& p) : PhysFunctor(p) {}
  static Schema schema() { return Component::baseSchema(); }
  void go(const Scene& scene, const Material& m1, const Material& m2, Contact& c) const override;
  std::unique_ptr<IPhys> newPhys() const override { return std::make_unique<RolFrictPhys>(); }
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Functors.hpp"

namespace sudodem {

/// SudoDEM's law for spheres: Cundall-Strack forces plus rolling and twisting springs.
class RollingResistanceLaw : public LawFunctor {
 public:
  explicit RollingResistanceLaw(const Params& p);
  static Schema schema();
  bool go(const Scene& scene, Contact& c) const override;

  bool useRollingResistance;
};

}  // namespace sudodem

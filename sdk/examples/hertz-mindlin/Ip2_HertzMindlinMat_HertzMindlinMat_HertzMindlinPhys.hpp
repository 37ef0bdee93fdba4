// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>

#include "HertzMindlinPhys.hpp"

#include "sudodem/Functors.hpp"

namespace hertzmindlin {

/// Builds the HertzMindlinPhys of a contact from the two materials: effective Young's and
/// shear moduli, the effective radius of the geometry, the effective mass of the pair, the
/// smaller friction angle and the damping ratio for the requested restitution.
class Ip2_HertzMindlinMat_HertzMindlinMat_HertzMindlinPhys : public sudodem::PhysFunctor {
 public:
  explicit Ip2_HertzMindlinMat_HertzMindlinMat_HertzMindlinPhys(const sudodem::Params& p);
  static sudodem::Schema schema();
  void go(const sudodem::Scene& scene, const sudodem::Material& m1, const sudodem::Material& m2,
          sudodem::Contact& c) const override;
  std::unique_ptr<sudodem::IPhys> newPhys() const override { return std::make_unique<HertzMindlinPhys>(); }

  sudodem::Real restitution;
};

}  // namespace hertzmindlin

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Functors.hpp"

namespace hertzmindlin {

/// The Hertz-Mindlin contact law (no-slip Mindlin with a Coulomb cap):
///   normal   Fn = (4/3) E* sqrt(R*) d^(3/2)  (+ viscous damping when restitution < 1)
///   shear    Fs <- rotate(Fs) - ks dUs,  ks = 8 G* sqrt(R* d),  |Fs| <= tan(phi) |Fn|
/// The forces stored in the physics are those on body 2; body 1 gets -(Fn + Fs).
class Law2_HertzGeom_HertzMindlinPhys : public sudodem::LawFunctor {
 public:
  explicit Law2_HertzGeom_HertzMindlinPhys(const sudodem::Params& p);
  static sudodem::Schema schema();
  bool go(const sudodem::Scene& scene, sudodem::Contact& c) const override;

  bool shear;
};

}  // namespace hertzmindlin

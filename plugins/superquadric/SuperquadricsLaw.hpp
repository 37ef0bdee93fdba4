// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Functors.hpp"

namespace sudodem {

class SuperquadricsGeom;
class SuperquadricsPhys;

/// SudoDEM's linear law for non-spherical particles: normal spring kn * depth, viscous
/// normal damping that never makes the force attractive, incremental shear spring turned
/// with the contact frame, Coulomb cap (viscous shear force only while sticking), force and
/// torques applied at the contact point. Ends the contact when the bodies separate.
class SuperquadricsLaw : public LawFunctor {
 public:
  explicit SuperquadricsLaw(const Params& p) : LawFunctor(p) {}
  static Schema schema();
  bool go(const Scene& scene, Contact& c) const override;

  /// The force computation, for tests.
  static void applyForces(const Scene& scene, const Contact& c, const SuperquadricsGeom& g, SuperquadricsPhys& p);
};

}  // namespace sudodem

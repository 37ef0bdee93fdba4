// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Functors.hpp"

namespace sudodem {

class ScGeom;
class FrictPhys;

/// Linear spring normal force, incremental shear spring with a Coulomb cap.
class Law2_ScGeom_FrictPhys_CundallStrack : public LawFunctor {
 public:
  explicit Law2_ScGeom_FrictPhys_CundallStrack(const Params& p);
  static Schema schema();
  bool go(const Scene& scene, Contact& c) const override;

  bool neverErase;

  /// The elastic-frictional step shared with RollingResistanceLaw: updates the phys
  /// forces and writes the contact's force and torques.
  static void applyForces(const Scene& scene, Contact& c, ScGeom& g, FrictPhys& p);
};

}  // namespace sudodem

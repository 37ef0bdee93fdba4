// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Functors.hpp"

namespace sudodem {

class Ig2_Sphere_Sphere_ScGeom : public GeomFunctor {
 public:
  explicit Ig2_Sphere_Sphere_ScGeom(const Params& p);
  static Schema schema();
  bool go(const Scene& scene, Contact& c) const override;

  Real interactionDetectionFactor;
  bool avoidGranularRatcheting;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <limits>
#include <string>

#include "sudodem/Scene.hpp"

namespace sudodem {

/// The critical time step of a scene, from what its materials declare (docs/user-guide.md,
/// "The time step"). For each dynamic body (not every degree of freedom blocked):
///   material with 'young' (FrictMat):  r sqrt(rho / E)   YADE's PWaveTimeStep: the time a
///       P-wave takes to cross the body's smallest radius r (a sphere's radius, a convex
///       shape's inscribed radius);
///   material with 'Kn' (RolFrictMat, SuperquadricsMat):  sqrt(m / Kn) = 1/omega, omega
///       the angular frequency of the body's mass m on the contact spring. The leapfrog
///       integrator is stable below 2/omega for a mass on a spring to a fixed body and
///       below sqrt(2)/omega for two equal bodies on one spring; 1/omega leaves a margin
///       for a body pressed by several contacts.
/// E and Kn are the largest of the scene's materials of that kind, fixed bodies' included:
/// a contact takes a mean of its two materials (or a wall's own Kn), never more than the
/// stiffer one. The scene's value is the smallest over the bodies.
class CriticalTimeStep {
 public:
  double dt = std::numeric_limits<double>::infinity();  ///< infinity: no body limits the step
  BodyId body = -1;                                     ///< the body that sets it
  /// How it was found: "r sqrt(rho/E) of body 3 (r = 0.001 m, rho = 2650 kg/m^3, E = 1e+08 Pa)".
  std::string how;

  bool limited() const { return body >= 0; }

  static CriticalTimeStep of(const Scene& scene);
  /// What a scene without a limiting body is told.
  static const char* unlimitedReason();
  /// The smallest radius of a shape: a convex shape's inscribed radius, else its bounding
  /// radius (infinite for a wall).
  static Real smallestRadius(const Shape& s);
};

}  // namespace sudodem

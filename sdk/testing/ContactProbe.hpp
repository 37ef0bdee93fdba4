// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sudodem/Functors.hpp"
#include "sudodem/Scene.hpp"

namespace sudodem::conformance {

/// Two bodies and one Ig2 -> Ip2 -> Law chain, outside any simulation: the conformance
/// tests move body 2 by hand and look at what the functors answer. Body 1 sits at the
/// origin; body 2 is placed along `direction()` at a centre distance (or, against a
/// plane, a distance from the plane) that the probe can bisect for first touch.
class ContactProbe {
 public:
  ContactProbe(std::shared_ptr<Shape> s1, std::shared_ptr<Material> m1, std::shared_ptr<Shape> s2,
               std::shared_ptr<Material> m2, const GeomFunctor& ig2, const PhysFunctor& ip2, bool ip2Swapped,
               const LawFunctor& law);

  struct Result {
    bool touching = false;  ///< the Ig2 made geometry and the law kept the contact
    Real depth = 0;
    Vector3r normal = Vector3r::Zero();
    Vector3r force1 = Vector3r::Zero();  ///< on body 1 (body 2 gets the opposite)
    Vector3r torque1 = Vector3r::Zero(), torque2 = Vector3r::Zero();
  };

  /// Unit vector along which body 2 is placed (the plane's normal, on its interacting
  /// side, when body 1 is a plane).
  Vector3r direction() const { return dir_; }
  /// Largest distance at which the bodies might touch (bounding radii).
  Real reach() const { return reach_; }
  /// A length typical of the smaller finite body, to scale overlaps.
  Real size() const { return size_; }

  /// A fresh contact with body 2 at distance d (velocities zero); `swapped` gives the
  /// functors the bodies in the other order (same-shape functors only).
  Result probe(Real d, bool swapped = false);
  /// Centre distance of first touch, by bisection; negative if none was found.
  Real touchDistance();

  /// Moves body 2 through `points` (positions relative to its start) with a persistent
  /// contact, velocity = displacement / dt, and returns the work the contact force did on
  /// body 2 (trapezoidal rule), the largest force seen and how many steps touched.
  struct Cycle {
    Real work = 0, maxForce = 0, pathLength = 0;
    int touchingSteps = 0;
  };
  Cycle cycle(const std::vector<Vector3r>& waypoints, int stepsPerLeg);

  Scene& scene() { return scene_; }

 private:
  Result evaluate(Contact& c, bool fresh);
  Scene scene_;
  const GeomFunctor& ig2_;
  const PhysFunctor& ip2_;
  bool ip2Swapped_;
  const LawFunctor& law_;
  Vector3r dir_;
  Real reach_ = 0, size_ = 0;
};

}  // namespace sudodem::conformance

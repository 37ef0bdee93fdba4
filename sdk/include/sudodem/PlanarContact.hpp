// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/ConvexBody.hpp"
#include "sudodem/Types.hpp"

namespace sudodem {

/// What the planar contact search found for bodies A and B.
struct PlanarContactResult {
  /// The projections of A and B on the x-y plane overlap (min delta > 0).
  bool touching = false;
  /// The angle of the normal n = (cos, sin, 0) at the minimum the search ended at
  /// (not touching: an angle whose delta is negative, a separation certificate).
  Real angle = 0;
  Real depth = 0;                       ///< delta at that angle: overlap (> 0) or minus a gap
  Vector3r normal = Vector3r::UnitX();  ///< (cos angle, sin angle, 0), from A to B
  Vector3r point1 = Vector3r::Zero();   ///< support point of A in +normal (global)
  Vector3r point2 = Vector3r::Zero();   ///< support point of B in -normal (global)
  int evaluations = 0;                  ///< support-pair evaluations (cost measure)
};

/// The contact of two convex bodies in a 2D scene (the x-y plane; bodies turn about z),
/// reduced to one unknown, the angle theta of the normal n = (cos theta, sin theta):
///   delta(theta) = n . (P_A(n) - P_B(-n)),
/// P the bodies' support points (position plus turned local support point). delta is the
/// support function of the Minkowski difference A - B, so its minimum over theta is the
/// penetration depth when A and B overlap and minus their distance otherwise (2D
/// separating-axis theorem); any theta with delta < 0 proves separation. With
/// t = (-sin theta, cos theta) and J the derivative of a support point with respect to the
/// direction (ConvexShape::supportPoint):
///   delta'  = t . (P_A - P_B),
///   delta'' = t . (J_A + J_B) t - delta.
/// The search minimises delta by Newton steps safeguarded by a bracket of the sign change
/// of delta' (bisection when a step leaves it, a step-length cap before one is known).
/// Only the x and y components of the support points enter, so any ConvexShape works
/// (a lamina with z = 0, a disk, a sphere). docs/shapes/superellipses-2d.md has the
/// tolerances and limits.
class PlanarContact {
 public:
  /// Samples of the cold start over the full circle. Each discrete local minimum of the
  /// samples is refined and the smallest kept: a minimum narrower than the spacing (a flat
  /// face of a very elongated, very blocky body seen edge-on) could be missed.
  int coldSamples = 64;
  /// Newton steps of one refinement before it stops with what it has.
  int maxIterations = 40;
  /// Convergence: |step| below this angle [rad].
  Real angleTolerance = 1e-12;
  /// Largest Newton step before a bracket is known [rad].
  Real maxStep = 0.3;

  /// delta and its two derivatives at theta (support points written to p1, p2).
  struct Sample {
    Real theta = 0, f = 0, df = 0, ddf = 0;
    Vector3r p1 = Vector3r::Zero(), p2 = Vector3r::Zero();
  };
  static Sample evaluate(const ConvexBody& A, const ConvexBody& B, Real theta);
  /// delta alone (no derivatives): a quick separation test of an angle.
  static Real overlap(const ConvexBody& A, const ConvexBody& B, Real theta);

  /// The local minimum of delta reached from theta0 (warm start).
  PlanarContactResult refine(const ConvexBody& A, const ConvexBody& B, Real theta0) const;
  /// The global minimum of delta: samples, then refinement of every discrete local minimum.
  PlanarContactResult cold(const ConvexBody& A, const ConvexBody& B) const;

 private:
  PlanarContactResult refineFrom(const ConvexBody& A, const ConvexBody& B, Sample s, bool haveLo, Real lo, bool haveHi,
                                 Real hi, int& evaluations) const;
};

}  // namespace sudodem

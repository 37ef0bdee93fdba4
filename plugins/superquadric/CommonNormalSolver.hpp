// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ConvexBody.hpp"
#include "sudodem/Declaration.hpp"

namespace sudodem {

/// What the common-normal search found for bodies A and B.
struct CommonNormalResult {
  bool touching = false;
  /// Unit direction c, from A towards B. Touching: the contact normal (the chord p1 - p2
  /// is parallel to it). Not touching: a separating direction (the projections of A and B
  /// on c do not overlap), when one was found.
  Vector3r normal = Vector3r::UnitX();
  Real depth = 0;                      ///< overlap of the projections on the normal
  Vector3r point1 = Vector3r::Zero();  ///< support point of A in +normal
  Vector3r point2 = Vector3r::Zero();  ///< support point of B in -normal
  int iterations = 0;                  ///< Newton iterations (all attempts)
  int evaluations = 0;                 ///< support-pair evaluations
  bool fallback = false;               ///< the robust path was needed
  /// Which stage found a touching result: 0 Newton from the guess, 1 from the centre line,
  /// 2 from the best of 26 directions, 3 pattern search.
  int stage = 0;
};

/// Contact of two convex bodies through their support functions h_A, h_B: minimises
///   f(c) = h_A(c) + h_B(-c)   over unit directions c,
/// the overlap of the projections of A and B on c (f is the support function of A - B).
/// f(c) < 0 for some c proves separation. For overlapping bodies a local minimum is a
/// common normal (p_A(c) - p_B(-c) parallel to c) and f there is the penetration depth.
/// Newton's method on the sphere with exact Hessians (from the support maps), line search
/// and Levenberg-Marquardt damping; warm-started from the previous normal. A minimum that
/// is not certified by a point inside both bodies, or a stalled search, falls back to a
/// restart from the centre line, Gilbert's distance algorithm on A - B (which either finds a
/// separating direction or proves overlap) and a restart from the best of 26 directions.
class CommonNormalSolver {
 public:
  Real angleTolerance = 1e-10;  ///< stop when the Newton step is below this [rad]
  int maxIterations = 50;       ///< per Newton attempt
  int gilbertIterations = 200;
  /// A new contact (no warm start) compares its minimum with f along the bodies' face
  /// (and, below eps 0.5, edge and corner) directions and restarts from lower ones: f has
  /// several local minima for elongated or blocky bodies and the penetration depth is the
  /// smallest. A warm-started contact follows its own minimum continuously.
  bool checkOtherMinima = true;

  /// Whether the unit direction c (from A towards B) separates the bodies, proved with the
  /// pow-free upper bounds of both support functions (no false positives; misses
  /// separations closer than the looseness of the bounds).
  static bool separatedByBound(const ConvexBody& A, const ConvexBody& B, const Vector3r& c) {
    return A.supportBoundRelative(c) + B.supportBoundRelative(-c) < c.dot(B.pos - A.pos);
  }
  /// The exact test: f(c) < 0 (one support-pair evaluation, no derivatives).
  static bool separatedAlong(const ConvexBody& A, const ConvexBody& B, const Vector3r& c) {
    return ConvexBody::supportRelativeSum(A, c, B, -c) < c.dot(B.pos - A.pos);
  }

  /// guess: initial direction (unit); warm: the guess comes from the previous step (the
  /// bodies probably touch, so the Hessian is computed at once).
  CommonNormalResult solve(const ConvexBody& A, const ConvexBody& B, const Vector3r& guess, bool warm) const;
};

/// The search parameters of a contact functor T that holds a CommonNormalSolver `solver`
/// (the functors of this plugin share them: declared here once).
template <class T>
void declareSolverParams(Declaration<T>& d) {
  d.real(
       "angleTolerance", [](T& t) -> Real& { return t.solver.angleTolerance; }, 1e-10,
       "the search stops when the Newton step turns the normal by less than this")
      .range(1e-15, 1e-2)
      .units("rad");
  d.integer(
       "maxIterations", [](T& t) -> int& { return t.solver.maxIterations; }, 50,
       "Newton iterations per attempt before the robust fallback")
      .range(1, 1000);
}

}  // namespace sudodem

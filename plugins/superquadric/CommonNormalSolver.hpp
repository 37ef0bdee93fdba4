// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "ConvexBody.hpp"
#include "sudodem/ConvexContact.hpp"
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
  /// Which stage found the result: 0 Newton from the guess, 1 Newton from the centre line,
  /// 2 GJK/EPA refined by Newton, 3 GJK/EPA's normal as it is (Newton did not improve it).
  int stage = 0;
};

/// How often the search left its Newton path, summed over all calls of one solver (relaxed
/// atomics: the parallel interaction loop shares the functor; only the GJK paths are
/// counted, so the Newton path of smooth bodies stays free of shared writes, and a GJK call
/// costs far more than its count). Read by the functors' attributes, which
/// `sudodem-run --timing` prints.
struct CommonNormalCounters {
  /// Searches of box-like bodies (both exponents below 0.5), decided by GJK/EPA: f has a local
  /// minimum near every face normal, EPA finds the smallest, and Newton crawls on the
  /// near-kinks of f at the minima (faces, edges).
  std::atomic<std::int64_t> gjkBlocky{0};
  /// Newton failed (stalled, or an uncertified minimum): GJK/EPA decided.
  std::atomic<std::int64_t> gjkAfterNewton{0};
  std::atomic<std::int64_t> gjkSeparated{0};  ///< of the GJK calls: separation proved
  std::atomic<std::int64_t> epaRefined{0};    ///< EPA's normal refined by Newton to a common normal
  /// EPA's normal kept where Newton stalled from it (a near-kink of f on a flat face); the
  /// depth is f at the best direction reached, an upper bound within EPA's tolerance.
  std::atomic<std::int64_t> epaUnrefined{0};
  /// GJK found the cores apart, but not along a direction that separates them by the exact
  /// support functions (a gap within GJK's tolerance): the contact is kept with depth f >= 0.
  std::atomic<std::int64_t> gjkMarginal{0};
  /// Newton searches of box-like pairs (with gjkForBlocky false) accepted at a near-kink of
  /// f, where no direction kinkResolution away descends.
  std::atomic<std::int64_t> kinkMinima{0};
  convex::Counters convex;  ///< the GJK/EPA routine's own

  CommonNormalCounters() = default;
  /// A copied solver starts its own count (the parameters are what a copy means).
  CommonNormalCounters(const CommonNormalCounters&) {}
  CommonNormalCounters& operator=(const CommonNormalCounters&) { return *this; }
};

/// Contact of two convex bodies through their support functions h_A, h_B: minimises
///   f(c) = h_A(c) + h_B(-c)   over unit directions c,
/// the overlap of the projections of A and B on c (f is the support function of A - B).
/// f(c) < 0 for some c proves separation. For overlapping bodies a local minimum is a
/// common normal (p_A(c) - p_B(-c) parallel to c) and f there is the penetration depth.
/// Newton's method on the sphere with exact Hessians (from the support maps), line search
/// and Levenberg-Marquardt damping; warm-started from the previous normal. A minimum that
/// is not certified by a point inside both bodies, or a stalled search, falls back to a
/// restart from the centre line (smooth bodies), then to GJK/EPA.
///
/// Box-like bodies (both exponents below 0.5: nearly flat faces, sharp edges) make f nearly
/// kinked at its minima and give it one near every face normal, where Newton crawls or
/// settles on a deeper minimum. Their searches (new or warm-started), and every search whose
/// Newton attempts fail, are decided by GJK/EPA on the same support functions (sudodem/ConvexContact.hpp,
/// margins 0): GJK proves separation or overlap, EPA's normal (the smallest overlap, i.e.
/// the global minimum of f) starts a short Newton refinement, and the lower f wins. Every
/// such call is counted (counters).
class CommonNormalSolver {
 public:
  Real angleTolerance = 1e-10;  ///< stop when the Newton step is below this [rad]
  int maxIterations = 50;       ///< per Newton attempt
  /// The angular resolution [rad] at which a Newton search of box-like bodies (EPA's
  /// refinement, or gjkForBlocky false) stopped at a near-kink of f is accepted as a
  /// minimum (no direction that far descends).
  Real kinkResolution = 1e-8;
  /// Newton iterations refining EPA's normal.
  int refineIterations = 4;
  /// Contacts of box-like bodies are decided by GJK/EPA (the smallest of the several local
  /// minima of f, every step); false: Newton from the guess (then GJK/EPA where it fails),
  /// which follows one local minimum.
  bool gjkForBlocky = true;
  convex::Tolerances gjkTolerances;
  mutable CommonNormalCounters counters;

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
  d.attribute(
      "gjkBlocky", [](const T& t) { return t.solver.counters.gjkBlocky.load(std::memory_order_relaxed); },
      "searches of box-like bodies (both exponents below 0.5) decided by GJK/EPA");
  d.attribute(
      "gjkAfterNewton", [](const T& t) { return t.solver.counters.gjkAfterNewton.load(std::memory_order_relaxed); },
      "searches whose Newton attempts failed, decided by GJK/EPA");
  d.attribute(
      "gjkSeparated", [](const T& t) { return t.solver.counters.gjkSeparated.load(std::memory_order_relaxed); },
      "GJK calls that proved separation");
  d.attribute(
      "epaRefined", [](const T& t) { return t.solver.counters.epaRefined.load(std::memory_order_relaxed); },
      "EPA normals refined by Newton to a common normal");
  d.attribute(
      "epaUnrefined", [](const T& t) { return t.solver.counters.epaUnrefined.load(std::memory_order_relaxed); },
      "EPA normals kept where Newton stalled from them (depth within EPA's tolerance)");
  d.attribute(
      "gjkMarginal", [](const T& t) { return t.solver.counters.gjkMarginal.load(std::memory_order_relaxed); },
      "GJK found a gap within its tolerance that no direction proved: kept as a contact of depth >= 0");
  d.attribute(
      "kinkMinima", [](const T& t) { return t.solver.counters.kinkMinima.load(std::memory_order_relaxed); },
      "Newton searches of box-like pairs accepted at a near-kink of f (no direction kinkResolution away descends)");
  d.attribute(
      "epaFallback", [](const T& t) { return t.solver.counters.convex.epaFallback.load(std::memory_order_relaxed); },
      "EPA could not expand its polytope (degenerate): the GJK/EPA routine's fallback answer used");
  d.attribute(
      "gjkIterationLimit",
      [](const T& t) { return t.solver.counters.convex.gjkIterationLimit.load(std::memory_order_relaxed); },
      "GJK stopped at its iteration limit (best bound used)");
}

}  // namespace sudodem

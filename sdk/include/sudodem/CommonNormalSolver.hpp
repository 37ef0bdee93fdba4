// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <utility>

#include "sudodem/ConvexBody.hpp"
#include "sudodem/ConvexContact.hpp"
#include "sudodem/Declaration.hpp"
#include "sudodem/ScGeom.hpp"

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
  /// 2 GJK/EPA refined by Newton, 3 GJK/EPA's normal as it is (Newton did not improve it),
  /// 4 EPA resumed from last step's polytope, its normal as it is (box-like bodies, solve's track).
  int stage = 0;
};

/// How often the search left its Newton path, summed over all calls of one solver (relaxed
/// atomics: the parallel interaction loop shares the functor; only the GJK paths are
/// counted, so the Newton path of smooth bodies stays free of shared writes, and a GJK call
/// costs far more than its count). Read by the functors' attributes, which
/// `sudodem-run --timing` prints.
struct CommonNormalCounters {
  /// Searches of box-like bodies (ConvexBody::blocky), decided by GJK/EPA: f has a local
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
/// Box-like bodies (ConvexBody::blocky: a superellipsoid with both exponents below 0.5, with
/// nearly flat faces and sharp edges) make f nearly kinked at its minima and give it one near
/// every face normal, where Newton crawls or settles on a deeper minimum. Their searches (new or warm-started), and
/// every search whose Newton attempts fail, are decided by GJK/EPA on the same support functions
/// (sudodem/ConvexContact.hpp, margins 0): GJK proves separation or overlap, EPA's normal (the smallest overlap, i.e.
/// the global minimum of f) starts a short Newton refinement, and the lower f wins. Every
/// such call is counted (counters). With solve's `track`, EPA resumes from the contact's
/// polytope of the last step (convex::EpaCache) and its answer is taken as it is.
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
  /// Whether the normal of an EPA resumed from last step's polytope (solve's track) is
  /// refined by Newton as a new EPA's is; false: EPA's normal as it is.
  bool refineResumed = false;
  convex::Tolerances gjkTolerances;
  /// GJK/EPA's tolerances for pairs with a box-like body (gjkTolerances for the others).
  convex::Tolerances blockyTolerances;
  mutable CommonNormalCounters counters;

  /// Whether the unit direction c (from A towards B) separates the bodies, proved with the
  /// pow-free upper bounds of both support functions (no false positives; misses
  /// separations closer than the looseness of the bounds).
  template <class Body>
  static bool separatedByBound(const Body& A, const Body& B, const Vector3r& c) {
    return A.supportBoundRelative(c) + B.supportBoundRelative(-c) < c.dot(B.pos - A.pos);
  }
  /// The exact test: f(c) < 0 (one support-pair evaluation, no derivatives).
  template <class Body>
  static bool separatedAlong(const Body& A, const Body& B, const Vector3r& c) {
    return Body::supportRelativeSum(A, c, B, -c) < c.dot(B.pos - A.pos);
  }

  /// guess: initial direction (unit); warm: the guess comes from the previous step (the
  /// bodies probably touch, so the Hessian is computed at once).
  /// Body: ConvexBody (any two ConvexShapes, through the virtual interface; compiled once,
  /// in the kernel) or a type derived from it that evaluates its own shapes without
  /// virtual calls (compiled where it is used).
  /// track (optional, box-like bodies): EPA's polytope of the contact's last search, read
  /// and updated: GJK/EPA resumes from it (convex::contact's cache), which needs a few
  /// support pairs where a new polytope needs some thirty.
  template <class Body>
  CommonNormalResult solve(const Body& A, const Body& B, const Vector3r& guess, bool warm,
                           convex::EpaCache* track = nullptr) const;
};

/// The warm start of the next search from the geometry of the last (ScGeom, or a type
/// derived from it, whose normal was that search's): the normal turned once more by the rotation it made
/// during the last step (n + (n_old x n) x n, second order in the step). The search then
/// starts within the motion's change of rate of the optimum and usually needs a single
/// evaluation.
inline Vector3r predictedNormal(const ScGeom& g) {
  if (g.isShearNew) return g.normal;
  const Vector3r p = g.normal + g.orthonormalAxis.cross(g.normal);
  const Real len = p.norm();
  return len > 0 && std::isfinite(len) ? Vector3r(p / len) : g.normal;
}

/// The search parameters and counters of a contact functor T that holds a
/// CommonNormalSolver `solver` (every functor using the search declares them alike).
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

// The search, a template on the body type.

namespace common_normal_detail {

struct Eval {
  Vector3r c = Vector3r::UnitX();
  Vector3r p1 = Vector3r::Zero(), p2 = Vector3r::Zero();
  Real f = 0;
  /// Derivatives of p1(c) and p2(-c) in the frames of A and B (globally R J R^T).
  Matrix3r J1 = Matrix3r::Zero(), J2 = Matrix3r::Zero();
  bool hasH = false;
};

/// Kink: Newton can no longer descend (a tiny step at a nonzero gradient, or no step the
/// line search accepts): a near-kink of f, at a minimum or a stiff direction.
enum class Outcome { Converged, Separated, Stalled, Kink };

/// A and B relative to A's centre (better rounding of f = h_A(c) + h_B(-c)).
template <class Body>
struct Pair {
  const Body& A;
  const Body& B;
  Real scale;  ///< a length: the sum of the bounding radii
  mutable int evaluations = 0;

  void evaluate(const Vector3r& c, Eval& e, bool wantH) const {
    Real h1, h2;
    e.c = c;
    Body::supportPair(A, c, h1, e.p1, wantH ? &e.J1 : nullptr, B, -c, h2, e.p2, wantH ? &e.J2 : nullptr);
    e.f = h1 + h2;
    e.hasH = wantH;
    ++evaluations;
  }
  bool certified(const Eval& e) const {
    // A point inside both bodies proves that they overlap. p2 lies on B's surface, so p2
    // inside A is enough (one inside test: the usual case of a shallow contact); then p1
    // inside B; then the midpoint inside both.
    // The hull tests first: no powers, and they settle most shallow contacts.
    constexpr Real kTol = 1e-9;
    if (A.hullContains(e.p1, e.p2) || B.hullContains(e.p2, e.p1)) return true;
    if (A.inside(e.p2) <= 1 + kTol || B.inside(e.p1) <= 1 + kTol) return true;
    const Vector3r m = 0.5 * (e.p1 + e.p2);
    return A.inside(m) <= 1 + kTol && B.inside(m) <= 1 + kTol;
  }
};

/// An orthonormal basis of the plane normal to the unit c, without a root and with one
/// division (Duff et al., "Building an orthonormal basis, revisited", JCGT 2017).
inline void tangentBasis(const Vector3r& c, Vector3r& t1, Vector3r& t2) {
  const Real sign = std::copysign(1.0, c.z());
  const Real a = -1 / (sign + c.z());
  const Real b = c.x() * c.y() * a;
  t1 = Vector3r(1 + sign * c.x() * c.x() * a, sign * b, -sign * c.x());
  t2 = Vector3r(b, sign + c.y() * c.y() * a, -c.y());
}

/// Newton on the sphere from `cur` (evaluated with its Hessian). Returns the outcome; on
/// Separated, `cur` is the evaluation with f < 0. `following`: the search continues last
/// step's contact, whose accuracy is angleTol (see the final step below). maxEvaluations:
/// support-pair evaluations this call may spend (a refinement of EPA's normal is short);
/// `cur` is then the best point reached.
template <class Body>
Outcome newton(const Pair<Body>& P, Eval& cur, Real angleTol, int maxIter, int& iterations, bool following = false,
               int maxEvaluations = std::numeric_limits<int>::max()) {
  const Real s = P.scale;
  const int evalLimit = maxEvaluations > std::numeric_limits<int>::max() - P.evaluations
                            ? std::numeric_limits<int>::max()
                            : P.evaluations + maxEvaluations;
  // The last Newton step is taken without a new evaluation when it is this short. A step
  // leaves an error of order its square: following a contact, about angleTol; otherwise
  // 1 % of it, with the support points' own second-order error at rounding level (the
  // depth of a new contact is then exact to rounding).
  const Real finalStep = following ? std::sqrt(angleTol) : 0.1 * std::sqrt(angleTol);
  const Real pointTol = following ? angleTol : 1e-12;
  for (int it = 0; it < maxIter; ++it) {
    ++iterations;
    if (P.evaluations >= evalLimit) return Outcome::Stalled;
    if (!cur.hasH) P.evaluate(cur.c, cur, true);
    Vector3r t1, t2;
    tangentBasis(cur.c, t1, t2);
    const Vector3r z = cur.p1 - cur.p2;
    const Real g1 = t1.dot(z), g2 = t2.dot(z);
    // Hessian of f in the tangent plane, T^T (J1 + J2) T, from the bodies' own frames: the
    // tangents turned into each frame instead of each J turned into the global one.
    const Vector3r uA1 = P.A.R.transpose() * t1, uA2 = P.A.R.transpose() * t2;
    const Vector3r uB1 = P.B.R.transpose() * t1, uB2 = P.B.R.transpose() * t2;
    const Vector3r JuA1 = cur.J1 * uA1, JuA2 = cur.J1 * uA2, JuB1 = cur.J2 * uB1, JuB2 = cur.J2 * uB2;
    // Riemannian Hessian of f on the sphere: T^T H T - f I.
    Real a = uA1.dot(JuA1) + uB1.dot(JuB1) - cur.f;
    Real b = 0.5 * (uA1.dot(JuA2) + uA2.dot(JuA1) + uB1.dot(JuB2) + uB2.dot(JuB1));
    Real d = uA2.dot(JuA2) + uB2.dot(JuB2) - cur.f;
    const Real mean = 0.5 * (a + d), dev = std::sqrt(0.25 * (a - d) * (a - d) + b * b);
    const Real lmin = mean - dev;
    Real mu = 0;
    if (!(lmin > 1e-9 * s)) mu = -lmin + 1e-3 * s;
    a += mu;
    d += mu;
    const Real invDet = 1 / (a * d - b * b);
    Real x1 = -(d * g1 - b * g2) * invDet, x2 = -(-b * g1 + a * g2) * invDet;
    Real len = std::sqrt(x1 * x1 + x2 * x2);
    if (!std::isfinite(len)) return Outcome::Stalled;
    // A tiny damped step is no proof of a minimum (only of a stiff direction).
    if (len < angleTol) {
      // Converged only where the gradient vanishes too, up to its rounding (amplified by the
      // Hessian where the support point moves fast): a tiny step at a nonzero gradient marks
      // a stiff direction or a kink (extreme exponents), not a minimum.
      const Real gnorm = std::sqrt(g1 * g1 + g2 * g2);
      const bool stationary = gnorm <= 1e-9 * s + 1e-14 * (std::abs(mean) + dev);
      return stationary ? Outcome::Converged : Outcome::Kink;
    }
    if (mu == 0 && len < finalStep) {
      // Within the quadratic-convergence region: take the last Newton step without a new
      // evaluation, moving the support points along their derivatives, if the neglected
      // second-order term (their movement times the turn) is below pointTol of the size.
      const Vector3r step = cur.c + x1 * t1 + x2 * t2;
      const Real invLen = 1 / step.norm();
      const Vector3r cn = step * invLen;
      // J c = 0 (support points are homogeneous of degree 0), so J (cn - c) = J (x1 t1 +
      // x2 t2) / |c + x1 t1 + x2 t2|, from the products above.
      const Vector3r d1 = P.A.R * ((x1 * invLen) * JuA1 + (x2 * invLen) * JuA2);
      const Vector3r d2 = P.B.R * ((x1 * invLen) * JuB1 + (x2 * invLen) * JuB2);
      if ((d1.norm() + d2.norm()) * len < pointTol * s) {
        cur.p1 += d1;
        cur.p2 -= d2;
        cur.c = cn;
        // f by its quadratic model on the sphere (mu = 0: the true Riemannian Hessian), whose
        // error is third order in the step; the linearised points would leave a second-order one.
        cur.f += g1 * x1 + g2 * x2 + 0.5 * (a * x1 * x1 + 2 * b * x1 * x2 + d * x2 * x2);
        return cur.f < 0 ? Outcome::Separated : Outcome::Converged;
      }
    }
    constexpr Real kMaxStep = 0.5;  // rad
    if (len > kMaxStep) {
      x1 *= kMaxStep / len;
      x2 *= kMaxStep / len;
      len = kMaxStep;
    }
    const Real slope = g1 * x1 + g2 * x2;  // directional derivative, < 0
    Real step = 1;
    bool accepted = false;
    Eval trial;
    for (int ls = 0; ls < 40 && P.evaluations < evalLimit; ++ls) {
      const Vector3r cn = (cur.c + step * (x1 * t1 + x2 * t2)).normalized();
      P.evaluate(cn, trial, true);
      if (trial.f < 0) {
        cur = trial;
        return Outcome::Separated;
      }
      // Armijo, or no change beyond rounding (near the minimum).
      if (trial.f <= cur.f + 1e-4 * step * slope || trial.f <= cur.f + 1e-15 * s) {
        accepted = true;
        break;
      }
      step *= 0.5;
    }
    if (!accepted) return P.evaluations < evalLimit ? Outcome::Kink : Outcome::Stalled;
    cur = trial;
  }
  return Outcome::Stalled;
}

/// Whether `cur` is a minimum of f at the angular resolution delta: f at 8 directions delta
/// away is not lower (beyond rounding). On the near-kinks of box-like bodies (a flat face
/// meets its rounded edge in the normal's space: the support point crosses the face for a
/// turn of the normal below rounding) Newton stops short of a vanishing gradient although
/// no direction descends; the depth there is exact to about delta times the slope of f.
template <class Body>
bool minimumAtResolution(const Pair<Body>& P, const Eval& cur, Real delta) {
  Vector3r t1, t2;
  tangentBasis(cur.c, t1, t2);
  const Real tol = 1e-15 * P.scale;
  Eval e;
  constexpr Real kDiag = 0.70710678118654752440;
  for (const auto& [a, b] : {std::pair<Real, Real>{1, 0},
                             {-1, 0},
                             {0, 1},
                             {0, -1},
                             {kDiag, kDiag},
                             {-kDiag, kDiag},
                             {kDiag, -kDiag},
                             {-kDiag, -kDiag}}) {
    P.evaluate((cur.c + delta * (a * t1 + b * t2)).normalized(), e, false);
    if (e.f < cur.f - tol) return false;
  }
  return true;
}

template <class Body>
convex::PlacedShape placed(const Body& b) {
  convex::PlacedShape p;
  p.shape = b.shape;
  p.pos = b.pos;
  p.R = b.R;
  p.margin = 0;
  p.size = b.reach;
  // A body type that evaluates two of its shapes together offers that to GJK/EPA.
  if constexpr (requires { b.convexPairSupport(); }) p.pairSupport = b.convexPairSupport();
  return p;
}

}  // namespace common_normal_detail

template <class Body>
CommonNormalResult CommonNormalSolver::solve(const Body& Ain, const Body& Bin, const Vector3r& guess, bool warm,
                                             convex::EpaCache* track) const {
  using namespace common_normal_detail;
  // Work relative to A's centre.
  Body A = Ain, B = Bin;
  const Vector3r origin = A.pos;
  A.pos.setZero();
  B.pos -= origin;
  const Pair<Body> P{A, B, A.reach + B.reach};
  CommonNormalResult r;
  auto finish = [&](const Eval& e, bool touching) {
    r.touching = touching;
    r.normal = e.c;
    r.depth = e.f;
    r.point1 = e.p1 + origin;
    r.point2 = e.p2 + origin;
    r.evaluations = P.evaluations;
    return r;
  };
  auto count = [](std::atomic<std::int64_t>& n) { n.fetch_add(1, std::memory_order_relaxed); };

  Vector3r centreLine = B.pos;
  const Real dn = centreLine.norm();
  centreLine = dn > 0 ? Vector3r(centreLine / dn) : Vector3r::UnitX();
  Vector3r c0 = guess;
  const Real gn = c0.norm();
  c0 = gn > 0 && std::isfinite(gn) ? Vector3r(c0 / gn) : centreLine;

  // GJK on the support functions decides, then EPA's normal (the smallest overlap) is
  // refined by Newton. A lower f is always the better answer: while the bodies overlap
  // every f(c) bounds the depth from above, and f < 0 proves separation.
  auto byGjk = [&]() {
    convex::WarmStart ws;
    ws.direction = c0;
    // Box-like pairs keep EPA's polytope for the next step (its points are in the bodies'
    // frames, which do not depend on the origin of this search).
    convex::EpaCache* cache = track != nullptr && (A.blocky || B.blocky) ? track : nullptr;
    const convex::Result g = convex::contact(
        placed(A), placed(B), ws, A.blocky || B.blocky ? blockyTolerances : gjkTolerances, &counters.convex, cache);
    if (g.resumed && !refineResumed && g.touching) {
      // EPA resumed from last step's polytope: its answer as it is (the polytope proves the
      // depth to EPA's tolerance), which is f and the support points along its normal already
      // (the least overlap seen; no second evaluation).
      r.stage = 4;
      r.touching = true;
      r.normal = g.normal;
      r.depth = g.depth;
      r.point1 = g.point1 + origin;
      r.point2 = g.point2 + origin;
      r.evaluations = P.evaluations;
      return r;
    }
    Eval e;
    const bool asItIs = g.resumed && !refineResumed;
    P.evaluate(g.normal, e, !asItIs);  // the Hessian only for the refinement
    if (e.f < 0) {
      count(counters.gjkSeparated);
      return finish(e, false);
    }
    if (asItIs) {
      r.stage = 4;
      return finish(e, true);
    }
    if (!g.touching) {
      // GJK's gap is within its tolerance and its direction does not separate by the exact
      // support functions: no proof either way; kept, f(normal) >= 0 is the overlap there.
      count(counters.gjkMarginal);
      r.stage = 3;
      return finish(e, true);
    }
    Eval cur = e;
    const Outcome o = newton(P, cur, angleTolerance, refineIterations, r.iterations, false, 2 * refineIterations);
    if (o == Outcome::Separated) {
      count(counters.gjkSeparated);
      return finish(cur, false);
    }
    if (o == Outcome::Converged || (o == Outcome::Kink && minimumAtResolution(P, cur, kinkResolution))) {
      count(counters.epaRefined);
      r.stage = 2;
    } else {
      count(counters.epaUnrefined);
      r.stage = 3;
    }
    // The line search only accepts descent: cur.f <= e.f.
    return finish(cur.f <= e.f ? cur : e, true);
  };

  const bool blocky = A.blocky || B.blocky;
  if (blocky && gjkForBlocky) {
    count(counters.gjkBlocky);
    r.fallback = true;
    return byGjk();
  }

  // 1. Newton from the guess; 2. (smooth bodies) from the centre line.
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (attempt == 1) {
      if (blocky || (c0 - centreLine).squaredNorm() < 1e-24) break;
      c0 = centreLine;
      r.fallback = true;
    }
    Eval cur;
    P.evaluate(c0, cur, warm || attempt > 0);
    if (cur.f < 0) return finish(cur, false);
    const Outcome o =
        newton(P, cur, angleTolerance, maxIterations, r.iterations, warm && attempt == 0 && A.smooth && B.smooth);
    if (o == Outcome::Separated) return finish(cur, false);
    const bool kinkMinimum = o == Outcome::Kink && blocky && minimumAtResolution(P, cur, kinkResolution);
    if ((o == Outcome::Converged || kinkMinimum) && P.certified(cur)) {
      if (kinkMinimum) count(counters.kinkMinima);
      r.stage = attempt;
      return finish(cur, true);
    }
  }
  r.fallback = true;
  count(counters.gjkAfterNewton);
  return byGjk();
}

/// The search on any two ConvexShapes, compiled once (kernel/src/CommonNormalSolver.cpp).
extern template CommonNormalResult CommonNormalSolver::solve<ConvexBody>(const ConvexBody&, const ConvexBody&,
                                                                         const Vector3r&, bool,
                                                                         convex::EpaCache*) const;

}  // namespace sudodem

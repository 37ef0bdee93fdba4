// SPDX-License-Identifier: GPL-3.0-or-later
#include "CommonNormalSolver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sudodem {

namespace {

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
struct Pair {
  const ConvexBody& A;
  const ConvexBody& B;
  Real scale;  ///< a length: the sum of the bounding radii
  mutable int evaluations = 0;

  void evaluate(const Vector3r& c, Eval& e, bool wantH) const {
    Real h1, h2;
    e.c = c;
    ConvexBody::supportPair(A, c, h1, e.p1, wantH ? &e.J1 : nullptr, B, -c, h2, e.p2, wantH ? &e.J2 : nullptr);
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
Outcome newton(const Pair& P, Eval& cur, Real angleTol, int maxIter, int& iterations, bool following = false,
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
bool minimumAtResolution(const Pair& P, const Eval& cur, Real delta) {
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

/// Box-like: both exponents below 0.5, so the faces are nearly flat and each pair of faces
/// makes a separate local minimum of f. (Not pointed shapes: for two tips touching along
/// an axis the symmetric normal is the physical one, though tilting it over an edge of
/// the tip gives a slightly smaller projection.)
bool isBlocky(const ConvexBody& b) {
  return b.sq != nullptr && !b.sq->isSphere && std::max(b.sq->eps1, b.sq->eps2) < 0.5;
}

/// No exponent below 0.5: f has no near-kinks (the support point of a flat face or a sharp
/// edge jumps across it), so a short Newton step is a reliable sign of convergence.
/// Of the other convex shapes only the sphere reaches this search (Ig2_Sphere_Superquadrics).
bool isSmooth(const ConvexBody& b) {
  return b.sq == nullptr || b.sq->isSphere || std::min(b.sq->eps1, b.sq->eps2) >= 0.5;
}

convex::PlacedShape placed(const ConvexBody& b) {
  convex::PlacedShape p;
  p.shape = b.shape;
  p.pos = b.pos;
  p.R = b.R;
  p.margin = 0;
  p.size = b.reach;
  return p;
}

}  // namespace

CommonNormalResult CommonNormalSolver::solve(const ConvexBody& Ain, const ConvexBody& Bin, const Vector3r& guess,
                                             bool warm) const {
  // Work relative to A's centre.
  ConvexBody A = Ain, B = Bin;
  const Vector3r origin = A.pos;
  A.pos.setZero();
  B.pos -= origin;
  const Pair P{A, B, A.reach + B.reach};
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
    const convex::Result g = convex::contact(placed(A), placed(B), ws, gjkTolerances, &counters.convex);
    Eval e;
    P.evaluate(g.normal, e, true);
    if (e.f < 0) {
      count(counters.gjkSeparated);
      return finish(e, false);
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

  const bool blocky = isBlocky(A) || isBlocky(B);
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
        newton(P, cur, angleTolerance, maxIterations, r.iterations, warm && attempt == 0 && isSmooth(A) && isSmooth(B));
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

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "Superquadrics.hpp"
#include "sudodem/ConvexShape.hpp"
#include "sudodem/Types.hpp"

namespace sudodem {

/// A convex body placed in the scene, seen through its support mapping: any ConvexShape
/// (a superquadric, a sphere, ...) turned by R and centred at pos. A superquadric is also
/// held as such (sq): two of them are evaluated together and without virtual calls, the
/// contact search's common case.
struct ConvexBody {
  Vector3r pos = Vector3r::Zero();
  Matrix3r R = Matrix3r::Identity();  ///< local -> global
  const ConvexShape* shape = nullptr;
  const Superquadrics* sq = nullptr;  ///< shape, when it is a superquadric
  Real reach = 0;                     ///< bounding radius
  Real inner = 0;                     ///< radius of a ball about pos inside the body

  static ConvexBody superquadric(const Superquadrics& s, const Vector3r& x, const Quaternionr& q) {
    ConvexBody b = placed(s, x);
    b.R = q.toRotationMatrix();
    b.sq = &s;
    return b;
  }
  /// A body in the global frame (R the identity), read through the ConvexShape interface
  /// alone: a sphere, whose orientation does not matter.
  static ConvexBody unturned(const ConvexShape& s, const Vector3r& x) { return placed(s, x); }

  /// Support point (global) in the unit global direction c; h = c . p; J (optional) the
  /// derivative of the support point with respect to c in the body's frame (globally
  /// R J R^T; the contact search needs it only in the tangent plane, which it turns into
  /// that frame).
  Vector3r support(const Vector3r& c, Real& h, Matrix3r* J) const {
    const Vector3r nl = R.transpose() * c;
    Real hl;
    const Vector3r sl = sq != nullptr ? sq->supportPoint(nl, hl, J) : shape->supportPoint(nl, hl, J);
    h = c.dot(pos) + hl;
    return pos + R * sl;
  }
  /// support() of two bodies at once (A in cA, B in cB), with the same results as two
  /// calls; two superquadrics are evaluated together (Superquadrics::supportPointPair).
  /// The derivatives JA, JB are in the bodies' frames.
  static void supportPair(const ConvexBody& A, const Vector3r& cA, Real& hA, Vector3r& pA, Matrix3r* JA,
                          const ConvexBody& B, const Vector3r& cB, Real& hB, Vector3r& pB, Matrix3r* JB) {
    if (A.sq == nullptr || B.sq == nullptr) {
      pA = A.support(cA, hA, JA);
      pB = B.support(cB, hB, JB);
      return;
    }
    const Vector3r nA = A.R.transpose() * cA, nB = B.R.transpose() * cB;
    Real hlA, hlB;
    Vector3r slA, slB;
    Superquadrics::supportPointPair(*A.sq, nA, hlA, slA, JA, *B.sq, nB, hlB, slB, JB);
    hA = cA.dot(A.pos) + hlA;
    hB = cB.dot(B.pos) + hlB;
    pA = A.pos + A.R * slA;
    pB = B.pos + B.R * slB;
  }
  /// supportRelative(cA) of A plus supportRelative(cB) of B, evaluated together.
  static Real supportRelativeSum(const ConvexBody& A, const Vector3r& cA, const ConvexBody& B, const Vector3r& cB) {
    if (A.sq == nullptr || B.sq == nullptr) return A.supportRelative(cA) + B.supportRelative(cB);
    Real hA, hB;
    Vector3r pA, pB;
    Superquadrics::supportPointPair(*A.sq, A.R.transpose() * cA, hA, pA, nullptr, *B.sq, B.R.transpose() * cB, hB, pB,
                                    nullptr);
    return hA + hB;
  }
  /// An upper bound of h(c) - c . pos for the unit global direction c, without real powers
  /// (Superquadrics::supportBound); exact for a sphere.
  Real supportBoundRelative(const Vector3r& c) const {
    const Vector3r nl = R.transpose() * c;
    return sq != nullptr ? sq->supportBound(nl) : shape->supportBound(nl);
  }
  /// h(c) - c . pos, exact.
  Real supportRelative(const Vector3r& c) const {
    const Vector3r nl = R.transpose() * c;
    return sq != nullptr ? sq->supportValue(nl) : shape->supportValue(nl);
  }
  /// Whether x lies in the convex hull of the surface point p and the inner ball, which the
  /// body contains: a few products instead of the powers of inside(). For the contact
  /// search's certificate, x is the other body's support point, a depth away from p along
  /// the normal, and this settles most shallow contacts. false: not proved.
  bool hullContains(const Vector3r& p, const Vector3r& x) const {
    const Real rho2 = inner * inner;
    if ((x - pos).squaredNorm() <= rho2) return true;
    // The cone from p tangent to the ball, up to the circle of tangency: with w = pos - p
    // and y = x - p, y within the cone's half-angle a (cos^2 a = 1 - rho^2 / |w|^2) and
    // its projection on w at most |w| cos^2 a.
    const Vector3r w = pos - p, y = x - p;
    const Real k = w.squaredNorm() - rho2, yw = y.dot(w);
    return k > 0 && yw >= 0 && yw <= k && yw * yw >= y.squaredNorm() * k;
  }
  /// Inside-outside function of a global point (< 1 inside, 1 on the surface).
  Real inside(const Vector3r& x) const {
    const Vector3r d = x - pos;
    const Vector3r dl = R.transpose() * d;
    return sq != nullptr ? sq->insideFunction(dl) : shape->insideFunction(dl);
  }

 private:
  static ConvexBody placed(const ConvexShape& s, const Vector3r& x) {
    ConvexBody b;
    b.pos = x;
    b.shape = &s;
    b.reach = s.boundingRadius();
    b.inner = s.inscribedRadius();
    return b;
  }
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/ConvexShape.hpp"
#include "sudodem/Types.hpp"

namespace sudodem {

/// A convex body placed in the scene, seen through its support mapping: any ConvexShape
/// turned by R and centred at pos, read through the ConvexShape interface (virtual calls).
/// The body type of the common-normal search (sudodem/CommonNormalSolver.hpp). A plugin
/// that wants its own shapes evaluated without virtual calls derives a body type from this
/// one and hides the evaluation functions (support, supportPair, supportRelativeSum,
/// supportBoundRelative, supportRelative, inside) with its own; the search is a template
/// on the body type.
struct ConvexBody {
  Vector3r pos = Vector3r::Zero();
  Matrix3r R = Matrix3r::Identity();  ///< local -> global
  const ConvexShape* shape = nullptr;
  Real reach = 0;  ///< bounding radius
  Real inner = 0;  ///< radius of a ball about pos inside the body
  /// Nearly flat faces and sharp edges (a superellipsoid with both exponents below 0.5):
  /// f of the search has a local minimum near every face normal and near-kinks at them, so
  /// the search lets GJK/EPA decide (CommonNormalSolver::gjkForBlocky).
  bool blocky = false;
  /// The support point moves smoothly with the direction (no flat faces or sharp edges
  /// that its derivative jumps across; a sphere, a superellipsoid with no exponent below
  /// 0.5): a short Newton step is then a reliable sign of convergence and a warm-started
  /// search may take its last step without a new evaluation. False is always safe (a
  /// little slower).
  bool smooth = false;

  /// The shape at x turned by q; blocky and smooth are the caller's to set.
  static ConvexBody placed(const ConvexShape& s, const Vector3r& x, const Quaternionr& q) {
    ConvexBody b = unturned(s, x);
    b.R = q.toRotationMatrix();
    return b;
  }
  /// The shape in the global frame (R the identity): a sphere, whose orientation does not
  /// matter.
  static ConvexBody unturned(const ConvexShape& s, const Vector3r& x) {
    ConvexBody b;
    b.pos = x;
    b.shape = &s;
    b.reach = s.boundingRadius();
    b.inner = s.inscribedRadius();
    return b;
  }

  /// Support point (global) in the unit global direction c; h = c . p; J (optional) the
  /// derivative of the support point with respect to c in the body's frame (globally
  /// R J R^T; the contact search needs it only in the tangent plane, which it turns into
  /// that frame).
  Vector3r support(const Vector3r& c, Real& h, Matrix3r* J) const {
    const Vector3r nl = R.transpose() * c;
    Real hl;
    const Vector3r sl = shape->supportPoint(nl, hl, J);
    h = c.dot(pos) + hl;
    return pos + R * sl;
  }
  /// support() of two bodies at once (A in cA, B in cB), with the same results as two
  /// calls (a derived body may evaluate its pair together). JA, JB in the bodies' frames.
  static void supportPair(const ConvexBody& A, const Vector3r& cA, Real& hA, Vector3r& pA, Matrix3r* JA,
                          const ConvexBody& B, const Vector3r& cB, Real& hB, Vector3r& pB, Matrix3r* JB) {
    pA = A.support(cA, hA, JA);
    pB = B.support(cB, hB, JB);
  }
  /// supportRelative(cA) of A plus supportRelative(cB) of B.
  static Real supportRelativeSum(const ConvexBody& A, const Vector3r& cA, const ConvexBody& B, const Vector3r& cB) {
    return A.supportRelative(cA) + B.supportRelative(cB);
  }
  /// An upper bound of h(c) - c . pos for the unit global direction c (ConvexShape::supportBound).
  Real supportBoundRelative(const Vector3r& c) const {
    const Vector3r nl = R.transpose() * c;
    return shape->supportBound(nl);
  }
  /// h(c) - c . pos, exact.
  Real supportRelative(const Vector3r& c) const {
    const Vector3r nl = R.transpose() * c;
    return shape->supportValue(nl);
  }
  /// Whether x lies in the convex hull of the surface point p and the inner ball, which the
  /// body contains: a few products instead of the inside function. For the contact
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
    return shape->insideFunction(dl);
  }
};

}  // namespace sudodem

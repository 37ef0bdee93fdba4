// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>

#include "Superquadrics.hpp"
#include "sudodem/CommonNormalSolver.hpp"
#include "sudodem/ConvexBody.hpp"
#include "sudodem/Types.hpp"

namespace sudodem {

/// The SDK's placed convex body (sudodem/ConvexBody.hpp) with a superquadric also held as
/// such (sq): two of them are evaluated together and without virtual calls, the contact
/// search's common case (CommonNormalSolver::solve is instantiated for this type in this
/// plugin). Other shapes (the sphere of Ig2_Sphere_Superquadrics) go through the
/// ConvexShape interface.
struct SuperquadricBody : ConvexBody {
  const Superquadrics* sq = nullptr;  ///< shape, when it is a superquadric

  static SuperquadricBody superquadric(const Superquadrics& s, const Vector3r& x, const Quaternionr& q) {
    SuperquadricBody b = placed(s, x);
    b.R = q.toRotationMatrix();
    b.sq = &s;
    // Box-like: both exponents below 0.5, so the faces are nearly flat and each pair of
    // faces makes a separate local minimum of f. (Not pointed shapes: for two tips touching
    // along an axis the symmetric normal is the physical one, though tilting it over an
    // edge of the tip gives a slightly smaller projection.)
    b.blocky = !s.isSphere && std::max(s.eps1, s.eps2) < 0.5;
    // No exponent below 0.5: f has no near-kinks (the support point of a flat face or a
    // sharp edge jumps across it).
    b.smooth = s.isSphere || std::min(s.eps1, s.eps2) >= 0.5;
    return b;
  }
  /// A body in the global frame (R the identity), read through the ConvexShape interface
  /// alone: a sphere, whose orientation does not matter (smooth).
  static SuperquadricBody unturned(const ConvexShape& s, const Vector3r& x) {
    SuperquadricBody b = placed(s, x);
    b.smooth = true;
    return b;
  }

  Vector3r support(const Vector3r& c, Real& h, Matrix3r* J) const {
    const Vector3r nl = R.transpose() * c;
    Real hl;
    const Vector3r sl = sq != nullptr ? sq->supportPoint(nl, hl, J) : shape->supportPoint(nl, hl, J);
    h = c.dot(pos) + hl;
    return pos + R * sl;
  }
  /// Two superquadrics are evaluated together (Superquadrics::supportPointPair).
  static void supportPair(const SuperquadricBody& A, const Vector3r& cA, Real& hA, Vector3r& pA, Matrix3r* JA,
                          const SuperquadricBody& B, const Vector3r& cB, Real& hB, Vector3r& pB, Matrix3r* JB) {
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
  static Real supportRelativeSum(const SuperquadricBody& A, const Vector3r& cA, const SuperquadricBody& B,
                                 const Vector3r& cB) {
    if (A.sq == nullptr || B.sq == nullptr) return A.supportRelative(cA) + B.supportRelative(cB);
    Real hA, hB;
    Vector3r pA, pB;
    Superquadrics::supportPointPair(*A.sq, A.R.transpose() * cA, hA, pA, nullptr, *B.sq, B.R.transpose() * cB, hB, pB,
                                    nullptr);
    return hA + hB;
  }
  /// For GJK/EPA on two superquadrics (convex::PlacedShape::pairSupport): their support
  /// points in one Superquadrics::supportPointPair, the same points as one by one; null for
  /// a shape read through the ConvexShape interface.
  convex::PlacedShape::PairSupport convexPairSupport() const { return sq != nullptr ? &convexSupportPair : nullptr; }
  static void convexSupportPair(const convex::PlacedShape& a, const Vector3r& da, const convex::PlacedShape& b,
                                const Vector3r& db, Vector3r& pa, Vector3r& pb) {
    // Only set on superquadric cores (convexPairSupport), and as supportPointFrom does: the
    // unit local direction, no derivatives.
    const auto& sa = static_cast<const Superquadrics&>(*a.shape);
    const auto& sb = static_cast<const Superquadrics&>(*b.shape);
    Real ha, hb;
    Vector3r la, lb;
    Superquadrics::supportPointPair(sa, (a.R.transpose() * da).normalized(), ha, la, nullptr, sb,
                                    (b.R.transpose() * db).normalized(), hb, lb, nullptr);
    pa = a.pos + a.R * la;
    pb = b.pos + b.R * lb;
  }
  /// Superquadrics::supportBound without real powers; exact for a sphere.
  Real supportBoundRelative(const Vector3r& c) const {
    const Vector3r nl = R.transpose() * c;
    return sq != nullptr ? sq->supportBound(nl) : shape->supportBound(nl);
  }
  Real supportRelative(const Vector3r& c) const {
    const Vector3r nl = R.transpose() * c;
    return sq != nullptr ? sq->supportValue(nl) : shape->supportValue(nl);
  }
  Real inside(const Vector3r& x) const {
    const Vector3r d = x - pos;
    const Vector3r dl = R.transpose() * d;
    return sq != nullptr ? sq->insideFunction(dl) : shape->insideFunction(dl);
  }

 private:
  static SuperquadricBody placed(const ConvexShape& s, const Vector3r& x) {
    SuperquadricBody b;
    static_cast<ConvexBody&>(b) = ConvexBody::unturned(s, x);
    return b;
  }
};

/// The search for this body type, compiled once (SuperquadricBody.cpp).
extern template CommonNormalResult CommonNormalSolver::solve<SuperquadricBody>(const SuperquadricBody&,
                                                                               const SuperquadricBody&, const Vector3r&,
                                                                               bool, convex::EpaCache*) const;

}  // namespace sudodem

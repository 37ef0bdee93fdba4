// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>

#include "sudodem/ConvexShape.hpp"
#include "sudodem/Declaration.hpp"

namespace sudodem {

/// A superellipsoid in its local (principal) frame:
///   (|x/rx|^(2/eps1) + |y/ry|^(2/eps1))^(eps1/eps2) + |z/rz|^(2/eps2) = 1,
/// centred on the body's position and turned with its orientation. With isSphere it is a
/// sphere of radius rx (rx = ry = rz and eps1 = eps2 = 1 are then required).
///
/// Everything contact detection needs comes from the support function
///   h(n) = max over the body of n . x = || ( ||(rx nx, ry ny)||_q1 , rz nz ) ||_q2,
/// q_i = 2 / (2 - eps_i) (the dual exponents of 2/eps_i), whose gradient is the support point
/// and whose Hessian is the derivative of the support point with respect to n.
///
/// Final, so that calls on a Superquadrics (the contact search's fast path) are not virtual.
class Superquadrics final : public ConvexShape {
 public:
  static constexpr const char* kTypeName = "Superquadrics";
  static constexpr const char* kTypeDoc =
      "Superellipsoid with semi-axes rx, ry, rz and exponents eps1, eps2 in [0.1, 2]; "
      "exact volume and inertia (Beta-function closed forms).";
  using Super = ConvexShape;
  static void declare(Declaration<Superquadrics>& d);
  /// Checks the parameters and computes the derived constants (throws ParamError).
  void configure() override;

  Real rx = 0, ry = 0, rz = 0, eps1 = 1, eps2 = 1;
  bool isSphere = false;

  Real volume() const override { return volume_; }
  MassProperties massProperties(Real density) const override;
  bool aspherical() const override { return !isSphere; }
  Real boundingRadius() const override { return rMax_; }
  /// A lower bound of the distance from the centre to the surface (the radius of a ball
  /// inside the body): min(rx, ry, rz) times 2^(1/q - 1/2) for each dual exponent q > 2,
  /// by the norm inequalities of the support function (exact for eps <= 1 and on the
  /// diagonal of a pointed cross-section).
  Real inscribedRadius() const override { return rMin_; }

  /// Principal moments of inertia per unit density (closed forms, Jaklic et al. 2000).
  const Vector3r& unitInertia() const { return unitInertia_; }

  /// Support function in a local direction n (any length; h is positively homogeneous).
  Real supportValue(const Vector3r& n) const override;
  /// Support point (local) in direction n; writes h(n) and, when J is given, the 3x3
  /// derivative of the support point with respect to n (symmetric, J n = 0).
  Vector3r supportPoint(const Vector3r& n, Real& h, Matrix3r* J = nullptr) const override;
  /// h(n_k) for the three local directions n_k = rows of R, evaluated together (the
  /// half-extents of the bounding box of a body turned by R).
  Vector3r supportValues(const Matrix3r& R) const;
  /// An upper bound of h(n) without real powers (local n, any length): each q-norm of
  /// the support function bounded by the chords of its convex profile. Exact along the
  /// local axes, at most 1.6 % too large per q-norm elsewhere (3.2 % for
  /// both); lets the contact search prove
  /// separation cheaply.
  Real supportBound(const Vector3r& n) const override;
  /// The inside-outside function F (F < 1 inside, 1 on the surface) of a local point.
  Real insideFunction(const Vector3r& x) const override;
  /// Surface point of the parametrisation (phi1 longitude, phi2 latitude).
  Vector3r surfacePoint(Real phi1, Real phi2) const;

  /// Largest distance of a surface point from the centre, found by a grid search over the
  /// parametrisation refined by a pattern search (computed once, in configure()).
  static Real farthestSurfaceDistance(const Superquadrics& s);

  /// An upper bound of a q-norm of 2-vectors by linear pieces (see normBound in the .cpp);
  /// euclidean: q = 2, computed exactly.
  struct NormBound {
    std::array<Real, 4> A{}, B{};
    bool euclidean = false;
  };

  /// A dual exponent q with the constants its q-norm needs (precomputed: a division is
  /// as costly as the rest of a power).
  struct Exponent {
    Real q = 2, qm1 = 1, invq = 0.5, invqm1 = -0.5;  ///< q, q - 1, 1/q, 1/q - 1
    bool maxNorm = false;                            ///< q = infinity (eps = 2)
  };
  const Exponent& innerExponent() const { return exp1_; }  ///< of the xy norm (eps1)
  const Exponent& outerExponent() const { return exp2_; }  ///< of the norm with z (eps2)

  /// supportPoint of two shapes at once (a in direction na, b in nb), with the same results
  /// as two calls: the contact search needs both, and their chains of powers are
  /// independent, so evaluated together their latencies overlap.
  static void supportPointPair(const Superquadrics& a, const Vector3r& na, Real& ha, Vector3r& pa, Matrix3r* Ja,
                               const Superquadrics& b, const Vector3r& nb, Real& hb, Vector3r& pb, Matrix3r* Jb);

 private:
  Real q1_ = 2, q2_ = 2;  ///< dual exponents 2/(2-eps), infinity for eps = 2
  Exponent exp1_, exp2_;
  /// Per level of supportBound (xy, then with z): the pieces of the chord bound.
  NormBound bound1_, bound2_;
  Real volume_ = 0, rMax_ = 0, rMin_ = 0;
  /// Constants of insideFunction (a division costs as much as a fast power).
  Real invRx_ = 1, invRy_ = 1, invRz_ = 1, insideE1_ = 2, insideE2_ = 2, insideE12_ = 1;
  Vector3r unitInertia_ = Vector3r::Zero();
};

}  // namespace sudodem

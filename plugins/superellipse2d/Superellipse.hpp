// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/ConvexShape.hpp"
#include "sudodem/Declaration.hpp"

namespace sudodem {

/// A superellipse (SudoDEM's 2D Superellipse) in the body's x-y plane,
///   |x/rx|^(2/eps) + |y/ry|^(2/eps) = 1,
/// a lamina (z = 0) for contact detection and a prism of length `thickness` along z for
/// the mass (SudoDEM's z_dim). eps = 1 is an ellipse, eps < 1 boxy, eps > 1 pointed.
///
/// Support function: with m = (rx nx, ry ny) and the dual exponent q = 2 / (2 - eps),
///   h(n) = ||m||_q,  support point p = (rx g0, ry g1), g the gradient of ||.||_q at m,
/// which is SudoDEM's Normal2Phi closed form (x = rx spow(cos phi, eps), ...) written
/// without the angle; J = diag(rx, ry) H diag(rx, ry), H the Hessian of the q-norm.
/// docs/shapes/superellipses-2d.md has the mass properties (exact polar moment: SudoDEM's
/// is 4 times larger) and the contact algorithm.
class Superellipse final : public ConvexShape {
 public:
  static constexpr const char* kTypeName = "Superellipse";
  static constexpr const char* kTypeDoc =
      "2D superellipse |x/rx|^(2/eps) + |y/ry|^(2/eps) = 1 in the body's x-y plane (2D scenes only); mass of the "
      "prism of length thickness along z; exact area and polar moment (Beta-function closed forms).";
  using Super = ConvexShape;
  static void declare(Declaration<Superellipse>& d);
  /// Checks the parameters and computes the derived constants (throws ParamError).
  void configure() override;

  Real rx = 1, ry = 1;
  Real eps = 1;
  Real thickness = 1;

  /// Area of the superellipse [m^2].
  Real area() const { return area_; }
  /// Polar moment of area about the centre, integral of x^2 + y^2 [m^4].
  Real polarMoment() const { return polar_; }
  /// Second moments of area, integrals of x^2 and of y^2 [m^4].
  Real momentXX() const { return mxx_; }
  Real momentYY() const { return myy_; }

  Real volume() const override { return area_ * thickness; }
  MassProperties massProperties(Real density) const override;
  /// The largest distance of a surface point from the centre (closed form, see configure()).
  Real boundingRadius() const override { return rMax_; }
  /// The smallest distance of a surface point from the centre.
  Real inscribedRadius() const override { return rIn_; }
  /// The rotation about z is about a principal axis: the integrator's spherical path
  /// (angular acceleration M / J, SudoDEM's 2D second-order damping) is exact.
  bool aspherical() const override { return false; }
  bool fitsDimension(int dimension) const override { return dimension == 2; }

  /// Support point (local, z = 0) in direction n of any length with a nonzero x-y part;
  /// the z component of n is ignored (a lamina). J: the 3x3 derivative with respect to n
  /// (zero z row and column).
  Vector3r supportPoint(const Vector3r& n, Real& h, Matrix3r* J = nullptr) const override;
  Real supportValue(const Vector3r& n) const override;
  /// |x/rx|^(2/eps) + |y/ry|^(2/eps) of the x-y part (< 1 inside, 1 on the surface).
  Real insideFunction(const Vector3r& x) const override;
  /// The surface point at parameter phi: (rx spow(cos phi, eps), ry spow(sin phi, eps)).
  Vector3r surfacePoint(Real phi) const;
  /// For pictures (VTK output): the prism of length `thickness` along z whose ends are the
  /// polygon of the 12 k outline points surfacePoint(2 pi i / 12 k), k = resolution (exactly
  /// on the curve; the parameter crowds them where the curve bends most: a boxy shape's
  /// corners, a pointed one's tips). Every vertex satisfies |x/rx|^(2/eps) + |y/ry|^(2/eps)
  /// = 1 to rounding and z = +-thickness/2; the polygon lies inside the curve, its largest
  /// radial gap is 0.1 % at k = 6 (ellipses: 1 - cos(pi / 12 k), as for a circle; eps 0.3
  /// to 1.7 measured below that; a quarter at 2 k), the prism's volume within 0.15 % of
  /// area x thickness (plugins/superellipse2d/tests/SurfaceMeshTest.cpp).
  SurfaceMesh surfaceMesh(int resolution) const override;

 private:
  Real q_ = 2;  ///< dual exponent 2 / (2 - eps)
  Real area_ = 0, polar_ = 0, mxx_ = 0, myy_ = 0, rMax_ = 0, rIn_ = 0;
};

}  // namespace sudodem

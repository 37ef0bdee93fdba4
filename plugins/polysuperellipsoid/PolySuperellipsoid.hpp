// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>

#include <nlohmann/json.hpp>

#include "sudodem/ConvexShape.hpp"
#include "sudodem/Declaration.hpp"

namespace sudodem {

/// A poly-superellipsoid (SudoDEM's PolySuperellipsoid): eight octants of superellipsoids
/// glued at the coordinate planes of its geometric frame, each with the semi-axes of its
/// octant (x > 0 takes rx+, x < 0 takes rx-, and so on):
///   (|x/rx|^(2/eps1) + |y/ry|^(2/eps1))^(eps1/eps2) + |z/rz|^(2/eps2) = 1.
/// The octants meet with a common tangent plane (the normal of every octant is parallel to
/// the coordinate plane there), so the body is convex and smooth for eps in (0, 2).
///
/// Frames. The geometric frame is the one the semi-axes are given in (origin at the
/// geometric centre, where the octants meet). The body's position is the mass centre and
/// its local frame the principal frame about it: massProperties().principalFrame turns the
/// geometric axes into the principal ones, so the body (orientation = scene `ori` times that
/// frame) appears as given. Every local quantity below (support point, inside function) is
/// in the principal frame about the mass centre unless its name says "geometric".
///
/// Support function: within the octant of the direction n the support point lies in the
/// same octant, so h(n) is that octant's superellipsoid support function,
///   h(n) = || ( ||(rx nx, ry ny)||_q1 , rz nz ) ||_q2,  q_i = 2 / (2 - eps_i),
/// with the semi-axes picked by the signs of n. Its gradient is the support point (the
/// cos^2 / sin^2 form of docs/shapes/polysuperellipsoids.md, without trigonometry) and its
/// Hessian the derivative of the support point with respect to n.
class PolySuperellipsoid final : public ConvexShape {
 public:
  static constexpr const char* kTypeName = "PolySuperellipsoid";
  static constexpr const char* kTypeDoc =
      "Poly-superellipsoid: eight superellipsoid octants with semi-axes rxyz = [rx+, rx-, ry+, ry-, rz+, rz-] and "
      "exponents eps = [eps1, eps2] in (0, 2); the body's position is the mass centre, exact volume and full "
      "inertia tensor (Beta-function closed forms) turned to its principal axes.";
  using Super = ConvexShape;
  static void declare(Declaration<PolySuperellipsoid>& d);
  /// Checks the parameters and computes the derived constants (throws ParamError).
  void configure() override;

  /// [rx+, rx-, ry+, ry-, rz+, rz-] as given (free-form JSON, checked in configure()).
  nlohmann::json rxyz = nlohmann::json::array();
  Vector2r eps = Vector2r(1, 1);

  Real volume() const override { return volume_; }
  MassProperties massProperties(Real density) const override;
  Real boundingRadius() const override { return rMax_; }
  /// A lower bound of the distance from the mass centre to the surface (see configure()).
  Real inscribedRadius() const override { return rIn_; }

  /// Support point (local) in direction n of any nonzero length; writes h(n) = n . p and,
  /// when J is given, the 3x3 derivative of the support point with respect to n (symmetric,
  /// J n = 0; discontinuous across the coordinate planes of the geometric frame, where the
  /// octant's semi-axes change).
  Vector3r supportPoint(const Vector3r& n, Real& h, Matrix3r* J = nullptr) const override;
  Real supportValue(const Vector3r& n) const override;
  /// The inside-outside function (< 1 inside, 1 on the surface) of a local point.
  Real insideFunction(const Vector3r& x) const override;

  /// The same in the geometric frame (origin at the geometric centre).
  Vector3r geometricSupportPoint(const Vector3r& n, Real& h, Matrix3r* J = nullptr) const;
  Real geometricInsideFunction(const Vector3r& x) const;
  /// The surface point of the octant picked by the signs of cos(phi1), sin(phi1),
  /// sin(phi2) (phi1 longitude, phi2 latitude), geometric frame.
  Vector3r geometricSurfacePoint(Real phi1, Real phi2) const;

  /// The six semi-axes, rx+, rx-, ry+, ry-, rz+, rz-.
  const std::array<Real, 6>& semiAxes() const { return r_; }
  Real eps1() const { return eps[0]; }
  Real eps2() const { return eps[1]; }
  /// The mass centre in the geometric frame.
  const Vector3r& massCentre() const { return centre_; }
  /// Columns: the principal axes in the geometric frame (local -> geometric: x_g = Q x + c).
  const Matrix3r& principalAxes() const { return axes_; }
  /// The inertia tensor per unit density about the mass centre, geometric frame (full).
  const Matrix3r& geometricInertia() const { return inertiaGeom_; }
  /// The inertia tensor per unit density about the geometric centre, geometric frame.
  const Matrix3r& inertiaAboutGeometricCentre() const { return inertiaOrigin_; }
  /// Principal moments per unit density.
  const Vector3r& unitInertia() const { return unitMoments_; }

  /// The moment integral of x^p y^q z^r over the octant x, y, z >= 0 of the superellipsoid
  /// with semi-axes a, b, c (the derivation is at its definition).
  static Real octantMoment(int p, int q, int r, Real a, Real b, Real c, Real e1, Real e2);

 private:
  std::array<Real, 6> r_{};
  Real q1_ = 2, q2_ = 2;  ///< dual exponents 2 / (2 - eps)
  Real volume_ = 0, rMax_ = 0, rIn_ = 0;
  Vector3r centre_ = Vector3r::Zero();
  Matrix3r axes_ = Matrix3r::Identity();
  bool turned_ = false;  ///< principal axes differ from the geometric ones
  Quaternionr principalFrame_ = Quaternionr::Identity();
  Matrix3r inertiaGeom_ = Matrix3r::Zero(), inertiaOrigin_ = Matrix3r::Zero();
  Vector3r unitMoments_ = Vector3r::Zero();
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "Superellipse.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "ExtrudedOutline.hpp"
#include "sudodem/FastMath.hpp"
#include "sudodem/ParamError.hpp"

namespace sudodem {

namespace {

Real betaFunction(Real x, Real y) { return std::exp(std::lgamma(x) + std::lgamma(y) - std::lgamma(x + y)); }

Real signedPow(Real v, Real e) { return std::copysign(std::pow(std::abs(v), e), v); }

/// The q-norm of (m0, m1) with its gradient and (optionally) Hessian, computed relative to
/// the larger component so that large q neither overflows nor underflows.
struct QNorm {
  Real value = 0, g0 = 0, g1 = 0, h00 = 0, h01 = 0, h11 = 0;
};

QNorm qNorm(Real m0, Real m1, Real q, bool hessian) {
  QNorm o;
  const Real a0 = std::abs(m0), a1 = std::abs(m1);
  const bool zeroBig = a0 >= a1;
  const Real big = zeroBig ? a0 : a1, small = zeroBig ? a1 : a0;
  if (!(big > 0)) return o;
  const Real r = small / big;
  // With S = 1 + r^q: v = big S^(1/q); g_big = S^((1-q)/q), g_small = r^(q-1) g_big;
  // S^(1/q) = S g_big. Two logarithms and two exponentials in all (the contact search
  // evaluates this twice per step and pair), the SDK's table-driven ones.
  const Real rq1 = r > 0 ? fastmath::exp((q - 1) * fastmath::log(r)) : 0.0;  // r^(q-1)
  const Real S = 1 + r * rq1;
  const Real gBig = fastmath::exp((1 - q) / q * fastmath::log(S));
  const Real gSmall = rq1 * gBig;
  o.value = big * S * gBig;
  o.g0 = std::copysign(zeroBig ? gBig : gSmall, m0);
  o.g1 = std::copysign(zeroBig ? gSmall : gBig, m1);
  if (hessian) {
    // H_ij = (q-1)/v (t_i^(q-2) delta_ij - g_i g_j), t_i = |m_i| / v: t_big^(q-2) =
    // S^((2-q)/q) = S g_big^2 and t_small^(q-2) = r^(q-2) times that. The latter is
    // infinite at r = 0 for q < 2 (a flat face of a blocky shape: its support point races
    // along the face there): r is floored, so that the search gets a finite, large
    // curvature.
    const Real dBig = S * gBig * gBig;
    constexpr Real kFloor = 1e-9;
    const Real dSmall = r > kFloor ? rq1 / r * dBig : fastmath::exp((q - 2) * fastmath::log(kFloor)) * dBig;
    const Real c = (q - 1) / o.value;
    o.h00 = c * ((zeroBig ? dBig : dSmall) - o.g0 * o.g0);
    o.h11 = c * ((zeroBig ? dSmall : dBig) - o.g1 * o.g1);
    o.h01 = -c * o.g0 * o.g1;
  }
  return o;
}

/// q = 2 (the ellipse): the Euclidean norm, without powers.
QNorm euclid(Real m0, Real m1, bool hessian) {
  QNorm o;
  o.value = std::hypot(m0, m1);
  if (!(o.value > 0)) return o;
  o.g0 = m0 / o.value;
  o.g1 = m1 / o.value;
  if (hessian) {
    const Real c = 1 / o.value;
    o.h00 = c * (1 - o.g0 * o.g0);
    o.h11 = c * (1 - o.g1 * o.g1);
    o.h01 = -c * o.g0 * o.g1;
  }
  return o;
}

/// r^2(s) = a^2 s^eps + b^2 (1 - s)^eps, s = cos^2 phi of the surface parameter: its one
/// interior stationary point, where (s / (1 - s))^(1 - eps) = (a / b)^2. Concave in s for
/// eps < 1 (the point is the maximum radius), convex for eps > 1 (the minimum).
Real stationaryRadius(Real a, Real b, Real eps) {
  const Real L = 2 * std::log(a / b) / (1 - eps);  // ln(s / (1 - s))
  // s = 1 / (1 + e^-L), 1 - s = 1 / (1 + e^L), without overflow.
  const Real s = L >= 0 ? 1 / (1 + std::exp(-L)) : std::exp(L) / (1 + std::exp(L));
  const Real s1 = L >= 0 ? std::exp(-L) / (1 + std::exp(-L)) : 1 / (1 + std::exp(L));
  return std::sqrt(a * a * std::pow(s, eps) + b * b * std::pow(s1, eps));
}

}  // namespace

void Superellipse::declare(Declaration<Superellipse>& d) {
  d.real("rx", &Superellipse::rx, 1, "semi-axis along the body's x axis").required().min(0, true).units("m");
  d.real("ry", &Superellipse::ry, 1, "semi-axis along the body's y axis").required().min(0, true).units("m");
  d.real("eps", &Superellipse::eps, 1, "shape exponent in (0, 2): 1 ellipse, < 1 boxy, > 1 pointed")
      .min(0, true)
      .max(2);
  d.real("thickness", &Superellipse::thickness, 1,
         "length of the prism along z used for the mass (SudoDEM's z_dim); contacts are planar")
      .min(0, true)
      .units("m");
}

void Superellipse::configure() {
  // The schema checks the signs; NaN and infinity get here.
  if (!(rx > 0) || !std::isfinite(rx)) throw ParamError("/rx", "rx must be positive and finite");
  if (!(ry > 0) || !std::isfinite(ry)) throw ParamError("/ry", "ry must be positive and finite");
  if (!(eps > 0 && eps < 2)) throw ParamError("/eps", "eps must lie in (0, 2), got " + std::to_string(eps));
  if (!(thickness > 0) || !std::isfinite(thickness))
    throw ParamError("/thickness", "thickness must be positive and finite");
  q_ = 2 / (2 - eps);
  // Area and second moments by the substitution x = rx u^(eps/2), y = ry v^(eps/2) on the
  // quadrant, which turns the region into the simplex u + v <= 1 (Dirichlet integrals):
  //   A = 2 rx ry eps B(eps/2, eps/2 + 1),
  //   int x^2 dA = 1/2 eps rx^3 ry B(3 eps/2, eps/2), int y^2 dA likewise with rx ry^3.
  area_ = 2 * rx * ry * eps * betaFunction(eps / 2, eps / 2 + 1);
  const Real b2 = betaFunction(1.5 * eps, eps / 2);
  mxx_ = 0.5 * eps * rx * rx * rx * ry * b2;
  myy_ = 0.5 * eps * rx * ry * ry * ry * b2;
  polar_ = mxx_ + myy_;
  // Extreme radii: the ends of the axes and the one interior stationary point of r^2(s).
  const Real lo = std::min(rx, ry), hi = std::max(rx, ry);
  if (eps < 1 && rx != ry) {
    rMax_ = std::max(hi, stationaryRadius(rx, ry, eps));
    rIn_ = lo;
  } else if (eps > 1 && rx != ry) {
    rMax_ = hi;
    rIn_ = std::min(lo, stationaryRadius(rx, ry, eps));
  } else if (eps < 1) {  // rx == ry: the diagonal, s = 1/2
    rMax_ = rx * std::sqrt(2 * std::pow(0.5, eps));
    rIn_ = rx;
  } else {
    rMax_ = hi;
    rIn_ = eps > 1 ? rx * std::sqrt(2 * std::pow(0.5, eps)) : lo;
  }
  // Rounding of the closed forms must not make the bound smaller than a surface point.
  rMax_ *= 1 + 1e-12;
  rIn_ *= 1 - 1e-12;
}

MassProperties Superellipse::massProperties(Real density) const {
  MassProperties mp;
  mp.mass = density * area_ * thickness;
  // The prism's moments about its principal axes: z the polar moment times thickness; x and
  // y (blocked in a 2D scene) the plate's moments plus its extent along z.
  const Real tz = mp.mass * thickness * thickness / 12;
  mp.inertia = Vector3r(density * thickness * myy_ + tz, density * thickness * mxx_ + tz, density * thickness * polar_);
  return mp;
}

Vector3r Superellipse::supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const {
  const QNorm k = q_ == 2 ? euclid(rx * n[0], ry * n[1], J != nullptr) : qNorm(rx * n[0], ry * n[1], q_, J != nullptr);
  h = k.value;
  if (J != nullptr) {
    J->setZero();
    (*J)(0, 0) = rx * rx * k.h00;
    (*J)(0, 1) = (*J)(1, 0) = rx * ry * k.h01;
    (*J)(1, 1) = ry * ry * k.h11;
  }
  return {rx * k.g0, ry * k.g1, 0};
}

Real Superellipse::supportValue(const Vector3r& n) const {
  return q_ == 2 ? std::hypot(rx * n[0], ry * n[1]) : qNorm(rx * n[0], ry * n[1], q_, false).value;
}

Real Superellipse::insideFunction(const Vector3r& x) const {
  const Real p = 2 / eps;
  return std::pow(std::abs(x[0] / rx), p) + std::pow(std::abs(x[1] / ry), p);
}

Vector3r Superellipse::surfacePoint(Real phi) const {
  return {rx * signedPow(std::cos(phi), eps), ry * signedPow(std::sin(phi), eps), 0};
}

SurfaceMesh Superellipse::surfaceMesh(int resolution) const {
  if (resolution < 1) throw std::invalid_argument("Superellipse::surfaceMesh: resolution must be at least 1");
  const int m = 12 * resolution;
  std::vector<Vector3r> outline;
  outline.reserve(m);
  for (int i = 0; i < m; ++i) outline.push_back(surfacePoint(2 * std::numbers::pi * i / m));
  return extrudedOutline(outline, thickness);
}

}  // namespace sudodem

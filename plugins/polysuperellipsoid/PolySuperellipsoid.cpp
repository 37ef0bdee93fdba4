// SPDX-License-Identifier: GPL-3.0-or-later
#include "PolySuperellipsoid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <Eigen/Eigenvalues>

#include "sudodem/ParamError.hpp"

namespace sudodem {

namespace {

inline Real betaFn(Real x, Real y) { return std::exp(std::lgamma(x) + std::lgamma(y) - std::lgamma(x + y)); }

/// A 2-vector q-norm (1 < q < infinity) with its gradient and Hessian.
struct Norm2 {
  Real v = 0, g0 = 0, g1 = 0, h00 = 0, h01 = 0, h11 = 0;
};

/// ||(m0, m1)||_q = (|m0|^q + |m1|^q)^(1/q), evaluated relative to the larger component so
/// that large q neither overflows nor underflows. With t_i = |m_i| / v: gradient
/// g_i = sgn(m_i) t_i^(q-1) (for the support point this is cos^eps phi or sin^eps phi of the
/// cos^2 / sin^2 form: cos^2 phi = t_0^q), Hessian H_ij = (q-1)/v [t_i^(q-2) delta_ij - g_i g_j].
Norm2 qnorm2(Real m0, Real m1, Real q, bool hessian) {
  Norm2 o;
  const Real a0 = std::abs(m0), a1 = std::abs(m1);
  const bool first = a0 >= a1;
  const Real M = first ? a0 : a1, small = first ? a1 : a0;
  if (!(M > 0)) return o;
  // Two powers: r^(q-1) and k = S^(1/q - 1), S = 1 + r^q; then v = M S k, the gradient
  // components k (larger) and r^(q-1) k (smaller).
  const Real r = small / M;
  const Real rq1 = r > 0 ? std::pow(r, q - 1) : 0.0;
  const Real S = 1 + r * rq1;
  const Real k = std::pow(S, 1 / q - 1);
  o.v = M * S * k;
  const Real gBig = k, gSmall = rq1 * k;
  const Real G0 = first ? gBig : gSmall, G1 = first ? gSmall : gBig;
  o.g0 = std::copysign(G0, m0);
  o.g1 = std::copysign(G1, m1);
  if (hessian) {
    // t_i^(q-2) = g_i / t_i with t_big = 1 / (S k), t_small = r t_big. It is infinite at
    // t = 0 for q < 2 (the support point of a rounded edge moves infinitely fast there):
    // bounded, as the finite value a derivative-based search needs.
    const Real tBig = 1 / (S * k), tSmall = r * tBig;
    const Real dBig = gBig / tBig;
    const Real dSmall = tSmall > 1e-8 ? gSmall / tSmall : std::pow(std::max(tSmall, 1e-12), q - 2);
    const Real c = (q - 1) / o.v;
    o.h00 = c * ((first ? dBig : dSmall) - G0 * G0);
    o.h11 = c * ((first ? dSmall : dBig) - G1 * G1);
    o.h01 = -c * o.g0 * o.g1;
  }
  return o;
}

/// The 6 permutations of the three axes, for matching principal axes to geometric ones.
constexpr std::array<std::array<int, 3>, 6> kPermutations{
    {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};

}  // namespace

void PolySuperellipsoid::declare(Declaration<PolySuperellipsoid>& d) {
  d.json("rxyz", &PolySuperellipsoid::rxyz, nullptr,
         "the six semi-axes [rx+, rx-, ry+, ry-, rz+, rz-] (each > 0) of the octants, geometric frame: x > 0 takes "
         "rx+, x < 0 takes rx-, and so on")
      .required()
      .units("m");
  d.vector2("eps", &PolySuperellipsoid::eps, {1, 1},
            "shape exponents [eps1, eps2], each in (0, 2): eps1 of the xy cross-sections, eps2 along z (1 ellipse, "
            "< 1 boxy, > 1 pointed)");
}

Real PolySuperellipsoid::octantMoment(int p, int q, int r, Real a, Real b, Real c, Real e1, Real e2) {
  // Integral of x^p y^q z^r over x, y, z >= 0, (X + Y)^(e1/e2) + Z <= 1, with
  // X = (x/a)^(2/e1), Y = (y/b)^(2/e1), Z = (z/c)^(2/e2):
  //  1. x = a X^(e1/2) gives x^p dx = a^(p+1) (e1/2) X^(alpha-1) dX, alpha = e1 (p+1)/2;
  //     likewise y (beta = e1 (q+1)/2) and z (gamma = e2 (r+1)/2, factor c^(r+1) e2/2).
  //  2. X = S t, Y = S (1 - t): the integral over t is B(alpha, beta), leaving
  //     S^(alpha+beta-1) dS.
  //  3. S = W^(e2/e1): S^(alpha+beta-1) dS = (e2/e1) W^(delta-1) dW, delta = e2 (p+q+2)/2.
  //  4. Dirichlet's integral over W + Z <= 1: Gamma(delta) Gamma(gamma) / Gamma(delta+gamma+1)
  //     = B(delta, gamma) / (delta + gamma), and delta + gamma = e2 (p+q+r+3)/2.
  // Together: a^(p+1) b^(q+1) c^(r+1) (e1 e2 / 4) B(alpha, beta) B(delta, gamma) / (p+q+r+3).
  // (p = q = r = 0 gives 1/8 of the volume of Jaklic et al. 2000, the second moments 1/8 of
  // their moments of inertia; docs/shapes/polysuperellipsoids.md.)
  const Real alpha = e1 * (p + 1) / 2, beta = e1 * (q + 1) / 2, gamma = e2 * (r + 1) / 2, delta = e2 * (p + q + 2) / 2;
  return std::pow(a, p + 1) * std::pow(b, q + 1) * std::pow(c, r + 1) * (e1 * e2 / 4) * betaFn(alpha, beta) *
         betaFn(delta, gamma) / (p + q + r + 3);
}

void PolySuperellipsoid::configure() {
  // The schema cannot check a JSON array's items nor a 2-vector's range: checked here.
  if (!rxyz.is_array() || rxyz.size() != 6) {
    throw ParamError("/rxyz",
                     "rxyz must be an array of six semi-axes [rx+, rx-, ry+, ry-, rz+, rz-], not " + rxyz.dump());
  }
  static constexpr const char* kNames[6] = {"rx+", "rx-", "ry+", "ry-", "rz+", "rz-"};
  for (std::size_t k = 0; k < 6; ++k) {
    const auto& v = rxyz[k];
    const std::string ptr = "/rxyz/" + std::to_string(k);
    if (!v.is_number())
      throw ParamError(ptr, std::string("semi-axis ") + kNames[k] + " must be a number, not " + v.dump());
    const Real x = v.get<Real>();
    if (!(x > 0) || !std::isfinite(x)) {
      throw ParamError(ptr,
                       std::string("semi-axis ") + kNames[k] + " must be a positive finite length, not " + v.dump());
    }
    r_[k] = x;
  }
  for (int k = 0; k < 2; ++k) {
    if (!(eps[k] > 0 && eps[k] < 2)) {
      throw ParamError("/eps/" + std::to_string(k),
                       std::string("shape exponent eps") + (k == 0 ? "1" : "2") + " = " + std::to_string(eps[k]) +
                           " is outside (0, 2) (0 is a box, at 2 and above the shape is no longer smooth or convex)");
    }
  }
  const Real e1 = eps[0], e2 = eps[1];
  q1_ = 2 / (2 - e1);
  q2_ = 2 / (2 - e2);

  // Moments of the eight octants about the geometric centre: octant (i, j, k) has the
  // semi-axes r[i], r[2+j], r[4+k] and the signs s = (1-2i, 1-2j, 1-2k); its moments are
  // those of the positive octant with the odd powers' signs. The products of inertia of an
  // octant do not vanish (x y > 0 throughout the positive octant); they cancel in the sum
  // only where opposite octants have equal semi-axes.
  Real V = 0;
  Vector3r first = Vector3r::Zero();
  Matrix3r second = Matrix3r::Zero();  // integral of x x^T
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      for (int k = 0; k < 2; ++k) {
        const Real a = r_[static_cast<std::size_t>(i)], b = r_[static_cast<std::size_t>(2 + j)],
                   c = r_[static_cast<std::size_t>(4 + k)];
        const Vector3r s(1 - 2 * i, 1 - 2 * j, 1 - 2 * k);
        V += octantMoment(0, 0, 0, a, b, c, e1, e2);
        first += s.cwiseProduct(Vector3r(octantMoment(1, 0, 0, a, b, c, e1, e2), octantMoment(0, 1, 0, a, b, c, e1, e2),
                                         octantMoment(0, 0, 1, a, b, c, e1, e2)));
        second(0, 0) += octantMoment(2, 0, 0, a, b, c, e1, e2);
        second(1, 1) += octantMoment(0, 2, 0, a, b, c, e1, e2);
        second(2, 2) += octantMoment(0, 0, 2, a, b, c, e1, e2);
        second(0, 1) += s[0] * s[1] * octantMoment(1, 1, 0, a, b, c, e1, e2);
        second(0, 2) += s[0] * s[2] * octantMoment(1, 0, 1, a, b, c, e1, e2);
        second(1, 2) += s[1] * s[2] * octantMoment(0, 1, 1, a, b, c, e1, e2);
      }
    }
  }
  second(1, 0) = second(0, 1);
  second(2, 0) = second(0, 2);
  second(2, 1) = second(1, 2);
  volume_ = V;
  centre_ = first / V;
  inertiaOrigin_ = second.trace() * Matrix3r::Identity() - second;
  // Parallel axes, the full tensor: the second moments about the mass centre are
  // second - V c c^T.
  const Matrix3r secondC = second - V * centre_ * centre_.transpose();
  inertiaGeom_ = secondC.trace() * Matrix3r::Identity() - secondC;

  const Matrix3r& I = inertiaGeom_;
  const Real off = std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2));
  axes_.setIdentity();
  if (off <= 1e-13 * I.trace()) {
    // Opposite octants equal in two of the three directions: the geometric axes are principal.
    unitMoments_ = I.diagonal();
  } else {
    const Eigen::SelfAdjointEigenSolver<Matrix3r> eig(I);
    const Matrix3r E = eig.eigenvectors();
    // The eigenvectors ordered and signed to lie nearest the geometric axes (local x is
    // then nearly the given x), right-handed.
    int bestP = 0;
    Real bestScore = -1;
    for (int p = 0; p < 6; ++p) {
      Real score = 0;
      for (int k = 0; k < 3; ++k)
        score += std::abs(E(k, kPermutations[static_cast<std::size_t>(p)][static_cast<std::size_t>(k)]));
      if (score > bestScore) bestScore = score, bestP = p;
    }
    const auto& perm = kPermutations[static_cast<std::size_t>(bestP)];
    for (int k = 0; k < 3; ++k) {
      const int col = perm[static_cast<std::size_t>(k)];
      axes_.col(k) = E.col(col) * (E(k, col) < 0 ? -1.0 : 1.0);
      unitMoments_[k] = eig.eigenvalues()[col];
    }
    if (axes_.determinant() < 0) {
      Eigen::Index weakest = 0;
      axes_.diagonal().cwiseAbs().minCoeff(&weakest);
      axes_.col(weakest) = -axes_.col(weakest);
    }
  }
  turned_ = !axes_.isIdentity(0.0);
  principalFrame_ = turned_ ? Quaternionr(axes_).normalized() : Quaternionr::Identity();
  if (turned_) axes_ = principalFrame_.toRotationMatrix();  // exactly the rotation the body turns by

  // Bounding radius: the farthest surface point from the mass centre, octant by octant, by
  // a grid over the octant's parametrisation refined by a pattern search from its best
  // three nodes (SudoDEM's sqrt(2) rule is not a bound for boxy shapes).
  constexpr int kGrid = 16;
  constexpr Real kHalfPi = std::numbers::pi / 2;
  Real best2 = 0;
  for (int oct = 0; oct < 8; ++oct) {
    const Real sx = (oct & 1) ? -1 : 1, sy = (oct & 2) ? -1 : 1, sz = (oct & 4) ? -1 : 1;
    const Real a = r_[(oct & 1) ? 1 : 0], b = r_[(oct & 2) ? 3 : 2], c = r_[(oct & 4) ? 5 : 4];
    auto dist2 = [&](Real p1, Real p2) {
      const Real c2 = std::pow(std::cos(p2), e2);
      const Vector3r x(sx * a * std::pow(std::cos(p1), e1) * c2, sy * b * std::pow(std::sin(p1), e1) * c2,
                       sz * c * std::pow(std::sin(p2), e2));
      return (x - centre_).squaredNorm();
    };
    std::array<std::pair<Real, std::pair<Real, Real>>, 3> top{};
    for (auto& t : top) t.first = -1;
    for (int i = 0; i <= kGrid; ++i) {
      for (int j = 0; j <= kGrid; ++j) {
        const Real p1 = kHalfPi * i / kGrid, p2 = kHalfPi * j / kGrid;
        const Real v = dist2(p1, p2);
        if (v > top[2].first) {
          top[2] = {v, {p1, p2}};
          std::sort(top.begin(), top.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
        }
      }
    }
    for (const auto& start : top) {
      Real v = start.first, p1 = start.second.first, p2 = start.second.second;
      for (Real step = kHalfPi / kGrid; step > 1e-11; step *= 0.5) {
        bool moved = true;
        while (moved) {
          moved = false;
          for (auto [d1, d2] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
            const Real u = std::clamp(p1 + d1 * step, 0.0, kHalfPi), w = std::clamp(p2 + d2 * step, 0.0, kHalfPi);
            const Real val = dist2(u, w);
            if (val > v) {
              v = val;
              p1 = u;
              p2 = w;
              moved = true;
            }
          }
        }
      }
      best2 = std::max(best2, v);
    }
  }
  rMax_ = std::sqrt(best2) * (1 + 1e-12);

  // Inscribed radius about the mass centre: min over unit n of h_c(n) = h(n) - n . c, bounded
  // from below three ways, the largest kept.
  //  (a) every octant's h(n) >= min(r) k(q1) k(q2) (norm inequalities, k(q) = 2^(1/q - 1/2)
  //      for q > 2, else 1), so h_c >= that - |c|;
  //  (b) the octahedron spanned by the six axis points lies inside: the distance from c to
  //      its faces where c is inside it;
  //  (c) h_c on a grid of directions (six cube faces, kIn^2 cells each) minus its Lipschitz
  //      constant rMax times the farthest any unit direction lies from the grid (the
  //      central projection shortens distances: at most the cell's half-diagonal sqrt(2)/kIn).
  auto kq = [](Real q) { return q > 2 ? std::pow(2.0, 1 / q - 0.5) : 1.0; };
  const Real rmin = *std::min_element(r_.begin(), r_.end());
  Real inner = rmin * kq(q1_) * kq(q2_) - centre_.norm();
  Real face = std::numeric_limits<Real>::infinity();
  for (int oct = 0; oct < 8; ++oct) {
    const Vector3r s((oct & 1) ? -1 : 1, (oct & 2) ? -1 : 1, (oct & 4) ? -1 : 1);
    const Vector3r inv(s[0] / r_[(oct & 1) ? 1 : 0], s[1] / r_[(oct & 2) ? 3 : 2], s[2] / r_[(oct & 4) ? 5 : 4]);
    // The face plane inv . x = 1 (through the three axis points of the octant).
    face = std::min(face, (1 - inv.dot(centre_)) / inv.norm());
  }
  inner = std::max(inner, face);
  constexpr int kIn = 16;
  Real hmin = std::numeric_limits<Real>::infinity();
  for (int f = 0; f < 6; ++f) {
    for (int i = 0; i < kIn; ++i) {
      for (int j = 0; j < kIn; ++j) {
        const Real u = -1 + (2 * i + 1.0) / kIn, w = -1 + (2 * j + 1.0) / kIn;
        Vector3r n;
        const int ax = f / 2;
        n[ax] = (f % 2) ? -1 : 1;
        n[(ax + 1) % 3] = u;
        n[(ax + 2) % 3] = w;
        hmin = std::min(hmin, supportValue(n.normalized()));
      }
    }
  }
  inner = std::max(inner, hmin - rMax_ * std::sqrt(2.0) / kIn);
  rIn_ = std::max(inner, 0.0) * (1 - 1e-12);
}

MassProperties PolySuperellipsoid::massProperties(Real density) const {
  MassProperties mp;
  mp.mass = density * volume_;
  mp.inertia = density * unitMoments_;
  mp.principalFrame = principalFrame_;
  return mp;
}

Vector3r PolySuperellipsoid::geometricSupportPoint(const Vector3r& n, Real& h, Matrix3r* J) const {
  const Real rx = n[0] >= 0 ? r_[0] : r_[1], ry = n[1] >= 0 ? r_[2] : r_[3], rz = n[2] >= 0 ? r_[4] : r_[5];
  const Real m0 = rx * n[0], m1 = ry * n[1], m2 = rz * n[2];
  const bool wantH = J != nullptr;
  const Norm2 a = qnorm2(m0, m1, q1_, wantH);
  const Norm2 b = qnorm2(a.v, m2, q2_, wantH);
  h = b.v;
  if (J != nullptr) {
    // The Hessian of N(m) = ||(||(m0, m1)||, m2)|| by the chain rule, then J = L H L with
    // L = diag(rx, ry, rz) (m = L n).
    const Real gr = b.g0;
    const Real H00 = b.h00 * a.g0 * a.g0 + gr * a.h00, H01 = b.h00 * a.g0 * a.g1 + gr * a.h01;
    const Real H11 = b.h00 * a.g1 * a.g1 + gr * a.h11;
    const Real H02 = b.h01 * a.g0, H12 = b.h01 * a.g1, H22 = b.h11;
    Matrix3r& M = *J;
    M(0, 0) = rx * rx * H00;
    M(1, 1) = ry * ry * H11;
    M(2, 2) = rz * rz * H22;
    M(0, 1) = M(1, 0) = rx * ry * H01;
    M(0, 2) = M(2, 0) = rx * rz * H02;
    M(1, 2) = M(2, 1) = ry * rz * H12;
  }
  return {rx * b.g0 * a.g0, ry * b.g0 * a.g1, rz * b.g1};
}

Vector3r PolySuperellipsoid::supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const {
  if (!turned_) {
    const Vector3r p = geometricSupportPoint(n, h, J) - centre_;
    h -= n.dot(centre_);
    return p;
  }
  const Vector3r ng = axes_ * n;
  const Vector3r p = axes_.transpose() * (geometricSupportPoint(ng, h, J) - centre_);
  h -= ng.dot(centre_);
  if (J != nullptr) *J = axes_.transpose() * (*J) * axes_;
  return p;
}

Real PolySuperellipsoid::supportValue(const Vector3r& n) const {
  Real h;
  supportPoint(n, h, nullptr);
  return h;
}

Real PolySuperellipsoid::geometricInsideFunction(const Vector3r& x) const {
  const Real rx = x[0] >= 0 ? r_[0] : r_[1], ry = x[1] >= 0 ? r_[2] : r_[3], rz = x[2] >= 0 ? r_[4] : r_[5];
  const Real e1 = eps[0], e2 = eps[1];
  const Real xy = std::pow(std::abs(x[0]) / rx, 2 / e1) + std::pow(std::abs(x[1]) / ry, 2 / e1);
  return std::pow(xy, e1 / e2) + std::pow(std::abs(x[2]) / rz, 2 / e2);
}

Real PolySuperellipsoid::insideFunction(const Vector3r& x) const {
  return geometricInsideFunction((turned_ ? Vector3r(axes_ * x) : x) + centre_);
}

Vector3r PolySuperellipsoid::geometricSurfacePoint(Real phi1, Real phi2) const {
  const Real c1 = std::cos(phi1), s1 = std::sin(phi1), c2 = std::cos(phi2), s2 = std::sin(phi2);
  const Real e1 = eps[0], e2 = eps[1];
  const Real rx = c1 >= 0 ? r_[0] : r_[1], ry = s1 >= 0 ? r_[2] : r_[3], rz = s2 >= 0 ? r_[4] : r_[5];
  const Real k2 = std::pow(std::abs(c2), e2);
  return {rx * std::copysign(std::pow(std::abs(c1), e1), c1) * k2,
          ry * std::copysign(std::pow(std::abs(s1), e1), s1) * k2, rz * std::copysign(std::pow(std::abs(s2), e2), s2)};
}

}  // namespace sudodem

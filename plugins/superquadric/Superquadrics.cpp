// SPDX-License-Identifier: GPL-3.0-or-later
#include "Superquadrics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "sudodem/FastMath.hpp"
#include "sudodem/ParamError.hpp"

namespace sudodem {

namespace {

/// A 2-vector q-norm with its gradient and Hessian (q > 1, q = inf for the max norm).
struct Norm2 {
  Real v = 0;
  Real g0 = 0, g1 = 0;
  Real h00 = 0, h01 = 0, h11 = 0;
};

/// ||(m0, m1)||_q = (|m0|^q + |m1|^q)^(1/q), evaluated relative to the larger component so
/// that large q neither overflows nor underflows. Gradient g_i = sgn(m_i) (|m_i|/v)^(q-1);
/// Hessian H_ij = (q-1)/v [ (|m_i|/v)^(q-2) delta_ij - g_i g_j ].
///
/// N independent q-norms ("lanes") at once, stage by stage: a q-norm is a chain of four
/// dependent table-driven log/exp evaluations, and the contact search needs the support
/// functions of both bodies at the same direction. Written lane by lane within each stage,
/// the chains of the two bodies are adjacent in the instruction stream and the processor
/// overlaps their latencies. Each lane computes exactly what the one-lane call computes.
///
/// The support function nests two q-norms, and the outer one's powers need only the
/// logarithm of the inner one's value. logValue (optional) receives ln v, formed from the
/// chain's ln S (ln v = ln M + ln S / q) before S^(1/q - 1) is known; given ln|m0| and
/// ln|m1| (log0, log1; read where the component is nonzero), the powers come from their
/// difference instead of the ratio's logarithm. The outer norm's chain then starts half a
/// chain earlier (no exp, division and log between the two).
template <int N>
inline void qnorm2Lanes(const Real* m0, const Real* m1, const Superquadrics::Exponent* const* e, bool wantHessian,
                        Norm2* o, const Real* log0 = nullptr, const Real* log1 = nullptr, Real* logValue = nullptr) {
  Real M[N], small[N], r[N], t[N], S[N], k[N], lr[N], ls[N], lM[N];
  bool first[N], powers[N];
  for (int l = 0; l < N; ++l) {
    const Real a0 = std::abs(m0[l]), a1 = std::abs(m1[l]);
    first[l] = a0 >= a1;
    M[l] = first[l] ? a0 : a1;
    small[l] = first[l] ? a1 : a0;
    o[l] = Norm2{};
    r[l] = M[l] > 0 ? small[l] / M[l] : 0.0;
    // With r = small / M: S = 1 + r^q in [1, 2], v = M S^(1/q), and the gradient components
    // are S^(1/q - 1) (larger) and r^(q-1) S^(1/q - 1) (smaller).
    powers[l] = M[l] > 0 && !e[l]->maxNorm && e[l]->q != 2;
  }
  if (log0 != nullptr) {
    for (int l = 0; l < N; ++l)
      lr[l] = powers[l] && small[l] > 0 ? std::min(first[l] ? log1[l] - log0[l] : log0[l] - log1[l], 0.0) : 0.0;
    for (int l = 0; l < N; ++l) t[l] = powers[l] && small[l] > 0 ? fastmath::exp(e[l]->qm1 * lr[l]) : 0.0;
    for (int l = 0; l < N; ++l) S[l] = 1 + (powers[l] && small[l] > 0 ? fastmath::exp(e[l]->q * lr[l]) : 0.0);
  } else {
    for (int l = 0; l < N; ++l) lr[l] = powers[l] && r[l] > 0 ? fastmath::log(r[l]) : 0.0;
    for (int l = 0; l < N; ++l) t[l] = powers[l] && r[l] > 0 ? fastmath::exp(e[l]->qm1 * lr[l]) : 0.0;
    for (int l = 0; l < N; ++l) S[l] = 1 + r[l] * t[l];
  }
  if (logValue != nullptr) {
    for (int l = 0; l < N; ++l) {
      if (log0 != nullptr)
        lM[l] = first[l] ? log0[l] : log1[l];
      else
        lM[l] = powers[l] ? fastmath::log(M[l]) : 0.0;
    }
  }
  for (int l = 0; l < N; ++l) ls[l] = powers[l] ? fastmath::log(S[l]) : 0.0;
  if (logValue != nullptr) {
    for (int l = 0; l < N; ++l) logValue[l] = powers[l] ? lM[l] + e[l]->invq * ls[l] : 0.0;
  }
  for (int l = 0; l < N; ++l) k[l] = powers[l] ? fastmath::exp(e[l]->invqm1 * ls[l]) : 0.0;
  for (int l = 0; l < N; ++l) {
    if (!(M[l] > 0)) continue;
    if (e[l]->maxNorm) {
      // eps = 2: the max norm; on a tie the support point is the middle of the edge.
      const Real a0 = std::abs(m0[l]), a1 = std::abs(m1[l]);
      o[l].v = M[l];
      const bool t0 = a0 == M[l], t1 = a1 == M[l];
      const Real w = (t0 && t1) ? 0.5 : 1.0;
      o[l].g0 = t0 ? std::copysign(w, m0[l]) : 0.0;
      o[l].g1 = t1 ? std::copysign(w, m1[l]) : 0.0;
      continue;
    }
    if (!powers[l]) {  // q = 2
      t[l] = r[l];
      S[l] = 1 + r[l] * r[l];
      k[l] = 1 / std::sqrt(S[l]);
    }
    const Real u = k[l] * S[l];
    o[l].v = M[l] * u;
    const Real Gbig = k[l], Gsmall = t[l] * k[l];
    const Real G0 = first[l] ? Gbig : Gsmall, G1 = first[l] ? Gsmall : Gbig;
    o[l].g0 = std::copysign(G0, m0[l]);
    o[l].g1 = std::copysign(G1, m1[l]);
    if (wantHessian) {
      // (|m_i|/v)^(q-2) = G_i u / r_i; for a vanishing component the power itself, bounded
      // (it is infinite at r = 0 when q < 2: the support point moves infinitely fast there).
      // The larger component has r_i = 1: no division (x / 1 is exact, so nothing changes).
      const Real q = e[l]->q;
      const Real dBig = Gbig * u;
      const Real dSmall = r[l] > 1e-8 ? Gsmall * u / r[l] : fastmath::pow(std::max(r[l], 1e-12) / u, q - 2);
      const Real c = e[l]->qm1 / o[l].v;
      o[l].h00 = c * ((first[l] ? dBig : dSmall) - G0 * G0);
      o[l].h11 = c * ((first[l] ? dSmall : dBig) - G1 * G1);
      o[l].h01 = -c * o[l].g0 * o[l].g1;
    }
  }
  if (logValue != nullptr) {
    // q = 2 and the max norm have no chain to take ln v from.
    for (int l = 0; l < N; ++l)
      if (!powers[l]) logValue[l] = o[l].v > 0 ? fastmath::log(o[l].v) : 0.0;
  }
}

/// Cheap upper bounds of the q-norm of a 2-vector (L, s), L >= s >= 0: psi(r) = ||(1, r)||_q
/// is convex in r (a norm along a line), so it lies below its chords: the interpolant at
/// r = 0, 1/4, 1/2, 3/4, 1 bounds it from above and, being convex too, is the largest of its
/// four pieces. ||(L, s)||_q <= max_k (A_k L + B_k s): no root, no power, exact at the nodes
/// (the axes and the diagonals among them) and at most 1.6 % too large for any q (a single
/// 1-, 2- or 4-norm was up to 2^(1/2 - 1/q) too large, which sent a third of the separation
/// tests of example 1 to an exact evaluation).
using NormBound = Superquadrics::NormBound;

NormBound normBound(Real q) {
  NormBound nb;
  if (q == 2) {
    nb.euclidean = true;
    return nb;
  }
  auto psi = [q](Real r) { return std::isinf(q) ? 1.0 : std::pow(1 + std::pow(r, q), 1 / q); };
  constexpr int kPieces = static_cast<int>(std::tuple_size_v<decltype(nb.A)>);
  for (int k = 0; k < kPieces; ++k) {
    const Real r0 = static_cast<Real>(k) / kPieces, r1 = static_cast<Real>(k + 1) / kPieces;
    const Real p0 = psi(r0), p1 = psi(r1);
    const auto i = static_cast<std::size_t>(k);
    nb.B[i] = (p1 - p0) * kPieces;
    nb.A[i] = p0 - nb.B[i] * r0;
  }
  return nb;
}

inline Real boundNorm(Real a, Real b, const NormBound& nb) {
  if (nb.euclidean) return std::sqrt(a * a + b * b);
  const Real L = std::max(a, b), s = std::min(a, b);
  const Real v01 = std::max(nb.A[0] * L + nb.B[0] * s, nb.A[1] * L + nb.B[1] * s);
  const Real v23 = std::max(nb.A[2] * L + nb.B[2] * s, nb.A[3] * L + nb.B[3] * s);
  return std::max(v01, v23);
}

inline Real spow(Real x, Real e) { return std::copysign(std::pow(std::abs(x), e), x); }

inline Real betaFn(Real x, Real y) { return std::exp(std::lgamma(x) + std::lgamma(y) - std::lgamma(x + y)); }

inline Real dualExponent(Real eps) { return eps >= 2 ? std::numeric_limits<Real>::infinity() : 2 / (2 - eps); }

}  // namespace

void Superquadrics::declare(Declaration<Superquadrics>& d) {
  d.real("rx", &Superquadrics::rx, 0, "semi-axis along the local x axis").required().min(0, true).units("m");
  d.real("ry", &Superquadrics::ry, 0, "semi-axis along the local y axis").required().min(0, true).units("m");
  d.real("rz", &Superquadrics::rz, 0, "semi-axis along the local z axis").required().min(0, true).units("m");
  d.real("eps1", &Superquadrics::eps1, 1,
         "shape exponent of the xy cross-sections (1 ellipse, < 1 boxy, > 1 pointed); in [0.1, 2]")
      .range(0.1, 2);
  d.real("eps2", &Superquadrics::eps2, 1, "shape exponent along z (1 ellipse, < 1 boxy, > 1 pointed); in [0.1, 2]")
      .range(0.1, 2);
  d.boolean("isSphere", &Superquadrics::isSphere, false,
            "treat the body as a sphere of radius rx (needs rx = ry = rz, eps1 = eps2 = 1)");
}

void Superquadrics::configure() {
  // The schema checks the ranges; these guard construction without the kernel's validation
  // (make() and construct() in tests and tools).
  for (auto [v, key] : {std::pair{rx, "/rx"}, std::pair{ry, "/ry"}, std::pair{rz, "/rz"}}) {
    if (!(v > 0) || !std::isfinite(v)) throw ParamError(key, "semi-axis must be a positive finite length");
  }
  for (auto [v, key] : {std::pair{eps1, "/eps1"}, std::pair{eps2, "/eps2"}}) {
    if (!(v >= 0.1 && v <= 2)) {
      throw ParamError(key, "shape exponent " + std::to_string(v) +
                                " is outside [0.1, 2] (below 0.1 the surface is too close to a box for the "
                                "contact solver, above 2 the shape is no longer convex)");
    }
  }
  if (isSphere && (ry != rx || rz != rx || eps1 != 1 || eps2 != 1)) {
    throw ParamError("/isSphere", "isSphere needs rx = ry = rz and eps1 = eps2 = 1 (a sphere of radius rx)");
  }
  q1_ = dualExponent(eps1);
  q2_ = dualExponent(eps2);
  for (auto [q, ex] : {std::pair{q1_, &exp1_}, std::pair{q2_, &exp2_}}) {
    ex->q = q;
    ex->maxNorm = std::isinf(q);
    ex->qm1 = q - 1;
    ex->invq = 1 / q;
    ex->invqm1 = 1 / q - 1;
  }
  invRx_ = 1 / rx;
  invRy_ = 1 / ry;
  invRz_ = 1 / rz;
  insideE1_ = 2 / eps1;
  insideE2_ = 2 / eps2;
  insideE12_ = eps1 / eps2;
  bound1_ = normBound(q1_);
  bound2_ = normBound(q2_);
  const Real a = rx * ry * rz * eps1 * eps2;
  if (isSphere) {
    volume_ = 4.0 / 3.0 * std::numbers::pi * rx * rx * rx;
    unitInertia_ = Vector3r::Constant(0.4 * volume_ * rx * rx);
    rMax_ = rx;
  } else {
    volume_ = 2 * a * betaFn(eps1 / 2, eps1 / 2) * betaFn(eps2 / 2 + 1, eps2);
    const Real b1 = betaFn(1.5 * eps1, eps1 / 2) * betaFn(eps2 / 2, 2 * eps2 + 1);
    const Real b2 = betaFn(eps1 / 2, eps1 / 2 + 1) * betaFn(1.5 * eps2, eps2 + 1);
    unitInertia_ = Vector3r(0.5 * a * (ry * ry * b1 + 4 * rz * rz * b2), 0.5 * a * (rx * rx * b1 + 4 * rz * rz * b2),
                            0.5 * a * (rx * rx + ry * ry) * b1);
    rMax_ = farthestSurfaceDistance(*this);
  }
  // ||v||_q >= ||v||_2 for q <= 2 and >= 2^(1/q - 1/2) ||v||_2 for q > 2 (2-vectors), so
  // h(n) >= rmin k1 k2 for unit n; the ball of that radius lies inside (h is the body's
  // support function). A hair less for the rounding.
  auto k = [](Real q) { return q > 2 ? std::pow(2.0, (std::isinf(q) ? 0.0 : 1 / q) - 0.5) : 1.0; };
  rMin_ = std::min({rx, ry, rz}) * (isSphere ? 1.0 : k(q1_) * k(q2_)) * (1 - 1e-12);
}

MassProperties Superquadrics::massProperties(Real density) const {
  MassProperties mp;
  mp.mass = density * volume_;
  mp.inertia = density * unitInertia_;
  return mp;
}

Real Superquadrics::supportValue(const Vector3r& n) const {
  Real h;
  supportPoint(n, h, nullptr);
  return h;
}

namespace {

/// The support points of N superquadrics (none a sphere) in local directions n[l], with
/// h[l] and, where J[l] is given, the derivatives: the q-norm lanes of qnorm2Lanes, inner
/// norms of all lanes first, then the outer ones.
template <int N>
void supportLanes(const Superquadrics* const* s, const Vector3r* n, Real* h, Vector3r* p, Matrix3r* const* J) {
  Real m0[N], m1[N];
  const Superquadrics::Exponent* ex[N];
  Norm2 a[N], b[N];
  bool wantH = false;
  for (int l = 0; l < N; ++l) wantH = wantH || J[l] != nullptr;
  Real m2[N], logInner[N], logZ[N];
  for (int l = 0; l < N; ++l) {
    m0[l] = s[l]->rx * n[l][0];
    m1[l] = s[l]->ry * n[l][1];
    m2[l] = s[l]->rz * n[l][2];
    ex[l] = &s[l]->innerExponent();
  }
  // ln|m2| for the outer norm, off the inner norm's chain.
  for (int l = 0; l < N; ++l) logZ[l] = m2[l] != 0 ? fastmath::log(std::abs(m2[l])) : 0.0;
  qnorm2Lanes<N>(m0, m1, ex, wantH, a, nullptr, nullptr, logInner);
  for (int l = 0; l < N; ++l) {
    m0[l] = a[l].v;
    m1[l] = m2[l];
    ex[l] = &s[l]->outerExponent();
  }
  qnorm2Lanes<N>(m0, m1, ex, wantH, b, logInner, logZ);
  for (int l = 0; l < N; ++l) {
    const Real rx = s[l]->rx, ry = s[l]->ry, rz = s[l]->rz;
    h[l] = b[l].v;
    const Real gr = b[l].g0;  // dN / d(inner norm)
    if (J[l] != nullptr) {
      // Hessian of N(m) = ||(||(m0, m1)||, m2)|| by the chain rule, then J = L H L with
      // L = diag(rx, ry, rz) (m = L n).
      const Real H00 = b[l].h00 * a[l].g0 * a[l].g0 + gr * a[l].h00;
      const Real H01 = b[l].h00 * a[l].g0 * a[l].g1 + gr * a[l].h01;
      const Real H11 = b[l].h00 * a[l].g1 * a[l].g1 + gr * a[l].h11;
      const Real H02 = b[l].h01 * a[l].g0, H12 = b[l].h01 * a[l].g1, H22 = b[l].h11;
      Matrix3r& M = *J[l];
      M(0, 0) = rx * rx * H00;
      M(1, 1) = ry * ry * H11;
      M(2, 2) = rz * rz * H22;
      M(0, 1) = M(1, 0) = rx * ry * H01;
      M(0, 2) = M(2, 0) = rx * rz * H02;
      M(1, 2) = M(2, 1) = ry * rz * H12;
    }
    p[l] = Vector3r(rx * gr * a[l].g0, ry * gr * a[l].g1, rz * b[l].g1);
  }
}

}  // namespace

Vector3r Superquadrics::supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const {
  if (isSphere) {
    const Real len = n.norm();
    h = rx * len;
    if (!(len > 0)) {
      if (J) J->setZero();
      return Vector3r::Zero();
    }
    const Vector3r u = n / len;
    if (J) *J = (rx / len) * (Matrix3r::Identity() - u * u.transpose());
    return rx * u;
  }
  const Superquadrics* self = this;
  Vector3r p;
  supportLanes<1>(&self, &n, &h, &p, &J);
  return p;
}

Vector3r Superquadrics::supportValues(const Matrix3r& R) const {
  Vector3r h;
  if (isSphere) {
    for (int k = 0; k < 3; ++k) h[k] = supportValue(R.row(k).transpose());
    return h;
  }
  const Superquadrics* s[3] = {this, this, this};
  const Vector3r n[3] = {R.row(0).transpose(), R.row(1).transpose(), R.row(2).transpose()};
  Real hv[3];
  Vector3r p[3];
  Matrix3r* const J[3] = {nullptr, nullptr, nullptr};
  supportLanes<3>(s, n, hv, p, J);
  return {hv[0], hv[1], hv[2]};
}

void Superquadrics::supportPointPair(const Superquadrics& sa, const Vector3r& na, Real& ha, Vector3r& pa, Matrix3r* Ja,
                                     const Superquadrics& sb, const Vector3r& nb, Real& hb, Vector3r& pb,
                                     Matrix3r* Jb) {
  if (sa.isSphere || sb.isSphere) {
    pa = sa.supportPoint(na, ha, Ja);
    pb = sb.supportPoint(nb, hb, Jb);
    return;
  }
  const Superquadrics* s[2] = {&sa, &sb};
  const Vector3r n[2] = {na, nb};
  Real h[2];
  Vector3r p[2];
  Matrix3r* const J[2] = {Ja, Jb};
  supportLanes<2>(s, n, h, p, J);
  ha = h[0];
  hb = h[1];
  pa = p[0];
  pb = p[1];
}

Real Superquadrics::supportBound(const Vector3r& n) const {
  if (isSphere) return rx * n.norm();
  const Real a = std::abs(rx * n[0]), b = std::abs(ry * n[1]), c = std::abs(rz * n[2]);
  // The outer norm is monotone in the inner one, so bounding the inner one first is valid.
  // The relative margin covers the rounding of the bounds where they are tight (at their
  // nodes they equal h, which libm-free powers may round the other way).
  return boundNorm(boundNorm(a, b, bound1_), c, bound2_) * (1 + 1e-12);
}

Real Superquadrics::insideFunction(const Vector3r& x) const {
  if (isSphere) return x.squaredNorm() / (rx * rx);
  // Called by the overlap certificate of every contact search: the fast powers.
  const Real xy = fastmath::pow(std::abs(x[0]) * invRx_, insideE1_) + fastmath::pow(std::abs(x[1]) * invRy_, insideE1_);
  return fastmath::pow(xy, insideE12_) + fastmath::pow(std::abs(x[2]) * invRz_, insideE2_);
}

Vector3r Superquadrics::surfacePoint(Real phi1, Real phi2) const {
  const Real c2 = std::pow(std::abs(std::cos(phi2)), eps2);
  return {rx * spow(std::cos(phi1), eps1) * c2, ry * spow(std::sin(phi1), eps1) * c2, rz * spow(std::sin(phi2), eps2)};
}

Real Superquadrics::farthestSurfaceDistance(const Superquadrics& s) {
  // The shape is symmetric in every coordinate plane: search one octant.
  constexpr int kGrid = 24;
  constexpr Real kHalfPi = std::numbers::pi / 2;
  auto r2 = [&s](Real p1, Real p2) { return s.surfacePoint(p1, p2).squaredNorm(); };
  std::array<std::pair<Real, std::pair<Real, Real>>, 3> best{};
  for (auto& b : best) b.first = -1;
  for (int i = 0; i <= kGrid; ++i) {
    for (int j = 0; j <= kGrid; ++j) {
      const Real p1 = kHalfPi * i / kGrid, p2 = kHalfPi * j / kGrid;
      const Real v = r2(p1, p2);
      if (v > best[2].first) {
        best[2] = {v, {p1, p2}};
        std::sort(best.begin(), best.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
      }
    }
  }
  Real result = best[0].first;
  for (const auto& start : best) {
    Real v = start.first, p1 = start.second.first, p2 = start.second.second;
    for (Real step = kHalfPi / kGrid; step > 1e-11; step *= 0.5) {
      bool moved = true;
      while (moved) {
        moved = false;
        for (auto [d1, d2] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
          const Real a = std::clamp(p1 + d1 * step, 0.0, kHalfPi), b = std::clamp(p2 + d2 * step, 0.0, kHalfPi);
          const Real w = r2(a, b);
          if (w > v) {
            v = w;
            p1 = a;
            p2 = b;
            moved = true;
          }
        }
      }
    }
    result = std::max(result, v);
  }
  // A hair of margin for the rounding of the parametrisation.
  return std::sqrt(result) * (1 + 1e-12);
}

}  // namespace sudodem

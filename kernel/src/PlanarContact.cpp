// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/PlanarContact.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace sudodem {

PlanarContact::Sample PlanarContact::evaluate(const ConvexBody& A, const ConvexBody& B, Real theta) {
  Sample s;
  s.theta = theta;
  const Real c = std::cos(theta), sn = std::sin(theta);
  const Vector3r n(c, sn, 0), t(-sn, c, 0);
  Matrix3r JA, JB;
  Real hA = 0, hB = 0;
  const Vector3r nA = A.R.transpose() * n;
  const Vector3r nB = -(B.R.transpose() * n);
  const Vector3r sA = A.shape->supportPoint(nA, hA, &JA);
  const Vector3r sB = B.shape->supportPoint(nB, hB, &JB);
  s.p1 = A.pos + A.R * sA;
  s.p2 = B.pos + B.R * sB;
  const Vector3r d = s.p1 - s.p2;
  s.f = n.dot(d);
  s.df = t.dot(d);
  // P_B is taken at -n, so its derivative along theta is -J_B t; the quadratic form keeps
  // its sign either way.
  const Vector3r tA = A.R.transpose() * t, tB = B.R.transpose() * t;
  s.ddf = tA.dot(JA * tA) + tB.dot(JB * tB) - s.f;
  return s;
}

Real PlanarContact::overlap(const ConvexBody& A, const ConvexBody& B, Real theta) {
  const Vector3r n(std::cos(theta), std::sin(theta), 0);
  return A.supportRelative(n) + B.supportRelative(-n) - n.dot(B.pos - A.pos);
}

namespace {

PlanarContactResult toResult(const PlanarContact::Sample& s, int evaluations) {
  PlanarContactResult r;
  r.angle = s.theta;
  r.depth = s.f;
  r.touching = s.f > 0;
  r.normal = Vector3r(std::cos(s.theta), std::sin(s.theta), 0);
  r.point1 = s.p1;
  r.point2 = s.p2;
  r.evaluations = evaluations;
  return r;
}

}  // namespace

PlanarContactResult PlanarContact::refineFrom(const ConvexBody& A, const ConvexBody& B, Sample s, bool haveLo, Real lo,
                                              bool haveHi, Real hi, int& evaluations) const {
  // delta' is scale-dependent: the tolerance on it is relative to the pair's size, and
  // makes the angle error ~ dfTol / delta'' and the depth error second order in it.
  const Real scale = std::max(A.reach + B.reach, Real(1e-300));
  const Real dfTol = 1e-10 * scale;
  // A step this small with delta' still large means delta'' is near-singular (the flat
  // face of a blocky superellipse, whose support point races along it): the search then
  // probes by at least this much, which soon brackets the minimum.
  constexpr Real kProbe = 1e-7;
  bool bracketed = haveLo && haveHi && lo < hi;
  if (bracketed) {
    if (s.df < 0) lo = std::max(lo, s.theta);
    if (s.df > 0) hi = std::min(hi, s.theta);
  }
  Real cap = maxStep;
  for (int it = 0; it < maxIterations; ++it) {
    if (std::abs(s.df) <= dfTol) break;
    if (bracketed && hi - lo <= angleTolerance) break;
    Real step;
    if (s.ddf > 0) {
      step = -s.df / s.ddf;
    } else {
      step = s.df > 0 ? -cap : cap;
    }
    step = std::clamp(step, -cap, cap);
    if (std::abs(step) < kProbe) step = s.df > 0 ? -kProbe : kProbe;
    Real next = s.theta + step;
    if (bracketed && !(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const Sample n = evaluate(A, B, next);
    ++evaluations;
    if (!bracketed) {
      // Every step goes downhill, so a sign change of delta' passes over a minimum.
      if (s.df < 0 && n.df > 0) {
        lo = s.theta;
        hi = n.theta;
        bracketed = lo < hi;
      } else if (s.df > 0 && n.df < 0) {
        lo = n.theta;
        hi = s.theta;
        bracketed = lo < hi;
      }
    } else {
      if (n.df < 0) lo = n.theta;
      if (n.df > 0) hi = n.theta;
    }
    // Keep the lower of the two points: a step that overshoots uphill (before a bracket
    // exists) is still used for the bracket, but never worsens the answer.
    if (n.f <= s.f || bracketed) {
      s = n;
    } else {
      cap = 0.5 * std::abs(step);
    }
    if (n.df == 0) {
      s = n;
      break;
    }
  }
  return toResult(s, evaluations);
}

PlanarContactResult PlanarContact::refine(const ConvexBody& A, const ConvexBody& B, Real theta0) const {
  int evaluations = 1;
  return refineFrom(A, B, evaluate(A, B, theta0), false, 0, false, 0, evaluations);
}

PlanarContactResult PlanarContact::cold(const ConvexBody& A, const ConvexBody& B) const {
  const int N = std::max(coldSamples, 8);
  const Vector3r d = B.pos - A.pos;
  // Start at the centre line: for bodies apart it usually separates at once.
  const Real theta0 = (d.x() == 0 && d.y() == 0) ? 0.0 : std::atan2(d.y(), d.x());
  const Real h = 2 * std::numbers::pi / N;
  // The scan needs delta alone (support values, no points or derivatives).
  std::vector<Real> f(static_cast<std::size_t>(N));
  int evaluations = 0;
  for (int i = 0; i < N; ++i) {
    const Real fi = overlap(A, B, theta0 + i * h);
    f[static_cast<std::size_t>(i)] = fi;
    ++evaluations;
    if (fi < 0) return toResult(evaluate(A, B, theta0 + i * h), evaluations + 1);
  }
  auto at = [&](int i) { return f[static_cast<std::size_t>((i % N + N) % N)]; };
  // Discrete local minima (cyclic), best first.
  std::vector<int> minima;
  for (int i = 0; i < N; ++i) {
    if (at(i) <= at(i - 1) && at(i) < at(i + 1)) minima.push_back(i);
  }
  if (minima.empty()) minima.push_back(0);  // delta constant (two disks): any angle
  std::sort(minima.begin(), minima.end(), [&](int a, int b) { return at(a) < at(b); });
  constexpr std::size_t kMaxRefined = 6;
  if (minima.size() > kMaxRefined) minima.resize(kMaxRefined);
  PlanarContactResult best;
  bool have = false;
  for (int i : minima) {
    // A discrete minimum: delta' changes sign between the neighbours (lo, hi) unless the
    // minimum is at a sample within rounding; the refinement checks their signs.
    const Real th = theta0 + i * h;
    const Sample prev = evaluate(A, B, th - h), next = evaluate(A, B, th + h);
    evaluations += 3;
    const PlanarContactResult r =
        refineFrom(A, B, evaluate(A, B, th), prev.df<0, th - h, next.df> 0, th + h, evaluations);
    if (!have || r.depth < best.depth) {
      best = r;
      have = true;
    }
    if (best.depth < 0) break;  // separation proved
  }
  best.evaluations = evaluations;
  return best;
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
// The only translation unit that includes CGAL: its templates are instantiated once here,
// and the tests that call the checker compile without them.
#include "ConvexReference.hpp"

#include <CGAL/Cartesian.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Mpzf.h>
#include <CGAL/Polytope_distance_d.h>
#include <CGAL/Polytope_distance_d_traits_3.h>
#include <CGAL/convex_hull_3.h>

#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace sudodem::testing {

namespace {

// The quadratic program runs on the input doubles with an exact number type: Mpzf holds
// every double exactly and is the fastest exact type CGAL offers the QP solver.
using DistanceKernel = CGAL::Cartesian<double>;
using DistanceTraits = CGAL::Polytope_distance_d_traits_3<DistanceKernel, CGAL::Mpzf, double>;
using PolytopeDistance = CGAL::Polytope_distance_d<DistanceTraits>;

using IK = CGAL::Exact_predicates_inexact_constructions_kernel;
using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using Triangle = std::array<std::size_t, 3>;
constexpr std::size_t kSmallSet = 12;

// The hull as vertices and triangles. CGAL 5.5's overload for that output passes the bare
// kernel as traits: with Epick its planes are constructed in double and the predicates on
// them are not exact (an assertion in the quickhull on rounded coplanar points). The
// traits with filtered predicates on point triples (what the mesh overloads use) are exact;
// Epeck constructs its planes exactly and is its own traits.
template <class Point>
void hull(const std::vector<Point>& pts, std::vector<Point>& verts, std::vector<Triangle>& tris) {
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  using Traits =
      std::conditional_t<std::is_same_v<K, IK>, CGAL::Convex_hull_traits_3<IK, CGAL::Default, CGAL::Tag_true>, K>;
  using It = typename std::vector<Point>::const_iterator;
  CGAL::convex_hull_3<It, void, std::vector<Point>, std::vector<Triangle>, Traits>(pts.begin(), pts.end(), verts, tris,
                                                                                   Traits());
}

IK::Point_3 toIK(const Vector3r& p) { return {p.x(), p.y(), p.z()}; }

std::vector<IK::Point_3> toIK(const PointSet& points) {
  std::vector<IK::Point_3> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(toIK(p));
  return out;
}

Vector3r toVector(const IK::Point_3& p) { return {p.x(), p.y(), p.z()}; }

// Four of the points that span a volume, if there are: with exact predicates no rounding
// can make a flat set look solid or the other way round. Their mean is strictly inside.
template <class Point>
std::optional<std::array<std::size_t, 4>> spanningPoints(const std::vector<Point>& pts) {
  const std::size_t n = pts.size();
  std::size_t i = 1;
  while (i < n && pts[i] == pts[0]) ++i;
  std::size_t j = i + 1;
  while (j < n && CGAL::collinear(pts[0], pts[i], pts[j])) ++j;
  std::size_t k = j + 1;
  while (k < n && CGAL::coplanar(pts[0], pts[i], pts[j], pts[k])) ++k;
  if (k >= n) return std::nullopt;
  return std::array<std::size_t, 4>{0, i, j, k};
}

bool spansVolume(const std::vector<IK::Point_3>& pts) { return spanningPoints(pts).has_value(); }

void requireVolume(const std::vector<IK::Point_3>& pts, const char* what) {
  if (!spansVolume(pts))
    throw std::invalid_argument(std::string(what) + ": the points do not span a volume (fewer than 4 or coplanar)");
}

// The hull's vertices are input points, so dropping the interior ones loses nothing; it
// shrinks the |A| |B| differences the penetration hulls.
std::vector<IK::Point_3> extremePoints(const PointSet& points) {
  auto pts = toIK(points);
  if (!spansVolume(pts)) return pts;
  std::vector<IK::Point_3> out;
  CGAL::extreme_points_3(pts, std::back_inserter(out));
  return out;
}

// Exact values (Gmpq here, the exact kernel's rational there), rounded once.
template <class Exact>
Real toReal(const Exact& q) {
  return CGAL::to_double(q);
}

}  // namespace

DistanceResult distance(const PointSet& A, const PointSet& B) {
  if (A.empty() || B.empty()) throw std::invalid_argument("distance: empty point set");
  std::vector<DistanceKernel::Point_3> pa, pb;
  pa.reserve(A.size());
  pb.reserve(B.size());
  for (const auto& p : A) pa.emplace_back(p.x(), p.y(), p.z());
  for (const auto& p : B) pb.emplace_back(p.x(), p.y(), p.z());
  const PolytopeDistance pd(pa.begin(), pa.end(), pb.begin(), pb.end());

  // Homogeneous coordinates (x, y, z, w): divided exactly, rounded once.
  auto point = [](auto first) {
    std::array<CGAL::Gmpq, 4> c;
    for (auto& x : c) x = CGAL::Gmpq(*first++);
    return std::array<CGAL::Gmpq, 3>{c[0] / c[3], c[1] / c[3], c[2] / c[3]};
  };
  const auto qa = point(pd.realizing_point_p_coordinates_begin());
  const auto qb = point(pd.realizing_point_q_coordinates_begin());
  const CGAL::Gmpq sq = CGAL::Gmpq(pd.squared_distance_numerator()) / CGAL::Gmpq(pd.squared_distance_denominator());

  DistanceResult r;
  r.pointA = {toReal(qa[0]), toReal(qa[1]), toReal(qa[2])};
  r.pointB = {toReal(qb[0]), toReal(qb[1]), toReal(qb[2])};
  r.squaredDistance = toReal(sq);
  r.distance = std::sqrt(r.squaredDistance);
  r.separated = CGAL::is_positive(sq);
  if (r.separated) {
    const Vector3r d(toReal(qb[0] - qa[0]), toReal(qb[1] - qa[1]), toReal(qb[2] - qa[2]));
    r.direction = d.normalized();
  }
  return r;
}

namespace {

PenetrationResult penetrationExact(const std::vector<IK::Point_3>& ea, const std::vector<IK::Point_3>& eb) {
  // The differences a - b of doubles are generally not doubles: formed in the exact kernel.
  std::vector<EK::Point_3> diff;
  diff.reserve(ea.size() * eb.size());
  for (const auto& a : ea) {
    const EK::Point_3 pa(a.x(), a.y(), a.z());
    for (const auto& b : eb) diff.push_back(pa - EK::Vector_3(b.x(), b.y(), b.z()));
  }
  const auto four = spanningPoints(diff);
  if (!four) throw std::invalid_argument("penetration: A - B does not span a volume");
  const auto& q = *four;
  const EK::Point_3 inside = CGAL::centroid(diff[q[0]], diff[q[1]], diff[q[2]], diff[q[3]]);
  std::vector<EK::Point_3> verts;
  std::vector<Triangle> tris;
  hull(diff, verts, tris);

  // n = (q - p) x (r - p), turned outwards by an exact test (CGAL 5.5 gave the hull of four points inwards),
  // and s = n . p is |n| times the signed distance of the plane from the origin (> 0 with
  // the origin inside). The key sign(s) s^2 / |n|^2 orders the facets exactly.
  struct Facet {
    EK::Vector_3 n;
    EK::FT key;
  };
  std::vector<Facet> facets;
  facets.reserve(tris.size());
  std::optional<std::size_t> best;
  for (const auto& t : tris) {
    const auto& p = verts[t[0]];
    EK::Vector_3 n = CGAL::cross_product(verts[t[1]] - p, verts[t[2]] - p);
    if (n == CGAL::NULL_VECTOR) continue;  // never from a hull of a solid; guards the division
    if (CGAL::orientation(p, verts[t[1]], verts[t[2]], inside) == CGAL::POSITIVE) n = -n;
    const EK::FT s = n * (p - CGAL::ORIGIN);
    EK::FT key = s * s / n.squared_length();
    if (CGAL::is_negative(s)) key = -key;
    facets.push_back({n, key});
    if (!best || facets.back().key < facets[*best].key) best = facets.size() - 1;
  }

  PenetrationResult r;
  r.facets = static_cast<int>(tris.size());
  if (!best) throw std::logic_error("penetration: the hull has no facet");
  const Facet& f = facets[*best];
  const auto key = CGAL::exact(f.key);
  r.overlapping = CGAL::is_positive(key);
  r.depth = (CGAL::is_negative(key) ? -1.0 : 1.0) * std::sqrt(std::abs(toReal(key)));
  r.normal =
      Vector3r(toReal(CGAL::exact(f.n.x())), toReal(CGAL::exact(f.n.y())), toReal(CGAL::exact(f.n.z()))).normalized();
  // Triangles of one plane share its key; count the planes (outward normals differ).
  std::vector<const EK::Vector_3*> planes;
  for (const auto& g : facets) {
    if (g.key != f.key) continue;
    bool seen = false;
    for (const auto* n : planes)
      if (CGAL::cross_product(*n, g.n) == CGAL::NULL_VECTOR && CGAL::is_positive((*n) * g.n)) seen = true;
    if (!seen) planes.push_back(&g.n);
  }
  r.nearestPlanes = static_cast<int>(planes.size());
  return r;
}

// The same in double precision: the differences rounded (half an ulp), the hull by exact
// predicates on them, the candidate normals and support values in double.
PenetrationResult penetrationDouble(const std::vector<IK::Point_3>& ea, const std::vector<IK::Point_3>& eb) {
  std::vector<IK::Point_3> diff;
  diff.reserve(ea.size() * eb.size());
  Real scale = 0;
  for (const auto& a : ea)
    for (const auto& b : eb) {
      diff.emplace_back(a.x() - b.x(), a.y() - b.y(), a.z() - b.z());
      scale = std::max({scale, std::abs(diff.back().x()), std::abs(diff.back().y()), std::abs(diff.back().z())});
    }
  const auto four = spanningPoints(diff);
  if (!four) throw std::invalid_argument("penetration: A - B does not span a volume");
  const auto& q = *four;
  const IK::Point_3 inside = CGAL::centroid(diff[q[0]], diff[q[1]], diff[q[2]], diff[q[3]]);
  std::vector<IK::Point_3> verts;
  std::vector<Triangle> tris;
  hull(diff, verts, tris);

  struct Facet {
    Vector3r n;  // unit, outwards
    Real offset;
  };
  std::vector<Facet> facets;
  facets.reserve(tris.size());
  std::size_t best = 0;
  for (const auto& t : tris) {
    const Vector3r p = toVector(verts[t[0]]);
    Vector3r n = (toVector(verts[t[1]]) - p).cross(toVector(verts[t[2]]) - p);
    if (!(n.squaredNorm() > 0)) continue;  // collinear in double: no direction to score
    n.normalize();
    if (CGAL::orientation(verts[t[0]], verts[t[1]], verts[t[2]], inside) == CGAL::POSITIVE) n = -n;
    // Not n . p: the rounded differences of coplanar points make slivers whose normals are
    // noise, and their planes could cut into the true difference. The support value
    // h_A(n) + h_B(-n) of the true A - B is, for any unit n, at least the depth, and equal
    // to it for the nearest facet's normal: noisy normals can only lose the minimum.
    Real hA = -std::numeric_limits<Real>::infinity(), lowB = std::numeric_limits<Real>::infinity();
    for (const auto& a : ea) hA = std::max(hA, n.dot(toVector(a)));
    for (const auto& b : eb) lowB = std::min(lowB, n.dot(toVector(b)));
    facets.push_back({n, hA - lowB});
    if (facets.back().offset < facets[best].offset) best = facets.size() - 1;
  }
  PenetrationResult r;
  r.facets = static_cast<int>(tris.size());
  if (facets.empty()) throw std::logic_error("penetration: the hull has no facet");
  r.depth = facets[best].offset;
  r.normal = facets[best].n;
  r.overlapping = r.depth > 0;
  // Ties within the rounding of the offsets (a few ulps of the coordinates).
  const Real tieTolerance = 64 * std::numeric_limits<Real>::epsilon() * scale;
  std::vector<Vector3r> planes;
  for (const auto& f : facets) {
    if (f.offset > r.depth + tieTolerance) continue;
    bool seen = false;
    for (const auto& n : planes) seen = seen || (n - f.n).norm() < 1e-9;
    if (!seen) planes.push_back(f.n);
  }
  r.nearestPlanes = static_cast<int>(planes.size());
  return r;
}

// Small sets in double precision without a hull: the facets of A - B have the normals of
// facets of A, of B, or cross products of an edge of A and one of B, all among the
// normals of point triples of A and of B and the cross products of point pairs, both
// signs. Scored by support values like the hull's normals: a direction that is no facet
// normal only scores at least the depth when overlapping (and still at most the distance
// when apart).
PenetrationResult penetrationSmall(const PointSet& A, const PointSet& B) {
  Real scale = 0;
  for (const auto* set : {&A, &B})
    for (const auto& p : *set) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  std::vector<Vector3r> candidates;
  auto triples = [&candidates](const PointSet& P) {
    for (std::size_t i = 0; i < P.size(); ++i)
      for (std::size_t j = i + 1; j < P.size(); ++j)
        for (std::size_t k = j + 1; k < P.size(); ++k) candidates.push_back((P[j] - P[i]).cross(P[k] - P[i]));
  };
  triples(A);
  triples(B);
  for (std::size_t i = 0; i < A.size(); ++i)
    for (std::size_t j = i + 1; j < A.size(); ++j)
      for (std::size_t k = 0; k < B.size(); ++k)
        for (std::size_t l = k + 1; l < B.size(); ++l) candidates.push_back((A[j] - A[i]).cross(B[l] - B[k]));

  struct Scored {
    Vector3r n;
    Real h;
  };
  std::vector<Scored> scored;
  scored.reserve(2 * candidates.size());
  std::size_t best = 0;
  for (const auto& c : candidates) {
    if (!(c.squaredNorm() > 0)) continue;
    for (const Real sign : {1.0, -1.0}) {
      const Vector3r n = sign * c.normalized();
      Real hA = -std::numeric_limits<Real>::infinity(), lowB = std::numeric_limits<Real>::infinity();
      for (const auto& a : A) hA = std::max(hA, n.dot(a));
      for (const auto& b : B) lowB = std::min(lowB, n.dot(b));
      scored.push_back({n, hA - lowB});
      if (scored.back().h < scored[best].h) best = scored.size() - 1;
    }
  }
  if (scored.empty()) throw std::invalid_argument("penetration: A - B does not span a volume");
  PenetrationResult r;
  r.depth = scored[best].h;
  r.normal = scored[best].n;
  r.overlapping = r.depth > 0;
  const Real tieTolerance = 64 * std::numeric_limits<Real>::epsilon() * 2 * scale;
  std::vector<Vector3r> planes;
  for (const auto& f : scored) {
    if (f.h > r.depth + tieTolerance) continue;
    bool seen = false;
    for (const auto& n : planes) seen = seen || (n - f.n).norm() < 1e-9;
    if (!seen) planes.push_back(f.n);
  }
  r.nearestPlanes = static_cast<int>(planes.size());
  return r;
}

}  // namespace

PenetrationResult penetration(const PointSet& A, const PointSet& B, Arithmetic arithmetic) {
  if (A.empty() || B.empty()) throw std::invalid_argument("penetration: empty point set");
  // Up to a dozen points each the candidates cost less than a hull of rotated boxes, whose
  // nearly coplanar faces send every predicate to exact arithmetic.
  if (arithmetic == Arithmetic::Double && A.size() <= kSmallSet && B.size() <= kSmallSet) return penetrationSmall(A, B);
  const auto ea = extremePoints(A);
  const auto eb = extremePoints(B);
  return arithmetic == Arithmetic::Exact ? penetrationExact(ea, eb) : penetrationDouble(ea, eb);
}

MassProperties massProperties(const PointSet& points) {
  const auto pts = toIK(points);
  requireVolume(pts, "massProperties");
  std::vector<IK::Point_3> verts;
  std::vector<Triangle> tris;
  hull(pts, verts, tris);

  // Tetrahedra from the vertex mean (inside the hull), in coordinates relative to it: no
  // cancellation against a far origin. Their volumes are taken unsigned: the orientation
  // of CGAL's triangles is not relied on (5.5 gave the hull of four points inwards). With v0 = 0, v1..v3 and s = v1 +
  // v2 + v3 a tetrahedron of volume V has int x dV = V s / 4 and int x x^T dV = V / 20 (sum v_i v_i^T + s s^T) (Tonon
  // 2004, eqs. for a, b, c, a', b', c').
  Vector3r c = Vector3r::Zero();
  for (const auto& v : verts) c += toVector(v);
  c /= static_cast<Real>(verts.size());
  Real volume = 0;
  Vector3r first = Vector3r::Zero();
  Matrix3r second = Matrix3r::Zero();
  for (const auto& t : tris) {
    const Vector3r v1 = toVector(verts[t[0]]) - c, v2 = toVector(verts[t[1]]) - c, v3 = toVector(verts[t[2]]) - c;
    const Real V = std::abs(v1.dot(v2.cross(v3))) / 6;
    const Vector3r s = v1 + v2 + v3;
    volume += V;
    first += V * s / 4;
    second += V / 20 * (v1 * v1.transpose() + v2 * v2.transpose() + v3 * v3.transpose() + s * s.transpose());
  }
  MassProperties m;
  m.volume = volume;
  m.vertices = static_cast<int>(verts.size());
  const Vector3r rel = first / volume;
  m.centroid = c + rel;
  const Matrix3r central = second - volume * rel * rel.transpose();
  m.inertia = central.trace() * Matrix3r::Identity() - central;
  return m;
}

std::vector<Vector3r> fibonacciDirections(int n, Real twist) {
  if (n <= 0) throw std::invalid_argument("fibonacciDirections: n must be positive");
  const Real golden = std::numbers::pi * (3 - std::sqrt(Real(5)));
  std::vector<Vector3r> dirs;
  dirs.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Real z = 1 - (2 * i + 1) / static_cast<Real>(n);
    const Real rho = std::sqrt(std::max(Real(0), 1 - z * z));
    const Real phi = golden * i + twist;
    dirs.emplace_back(rho * std::cos(phi), rho * std::sin(phi), z);
  }
  return dirs;
}

PointSet hullOfSamples(const SupportFunction& support, int n) {
  PointSet pts;
  for (const auto& d : fibonacciDirections(n)) pts.push_back(support(d));
  return pts;
}

Real samplingTolerance(const SupportFunction& support, const PointSet& samples, int checkDirections) {
  if (samples.empty()) throw std::invalid_argument("samplingTolerance: no samples");
  const int n = checkDirections > 0 ? checkDirections : 8 * static_cast<int>(samples.size());
  Real worst = 0;
  // An irrational twist: the check lattice shares no direction with the samples'.
  for (const auto& d : fibonacciDirections(n, std::numbers::sqrt2)) {
    Real hs = -std::numeric_limits<Real>::infinity();
    for (const auto& p : samples) hs = std::max(hs, d.dot(p));
    worst = std::max(worst, d.dot(support(d)) - hs);
  }
  return worst;
}

PointSet transformed(const PointSet& points, const Matrix3r& R, const Vector3r& pos) {
  PointSet out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(R * p + pos);
  return out;
}

}  // namespace sudodem::testing

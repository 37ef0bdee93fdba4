// SPDX-License-Identifier: GPL-3.0-or-later
#include "VoronoiCell.hpp"

#include <algorithm>

#include "ConvexHull.hpp"
#include "sudodem/Rng.hpp"

namespace sudodem {

std::vector<Vector3r> VoronoiCell::nuclei(std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Vector3r> out{Vector3r::Constant(5.0)};
  const Real minSq = kMinSpacing * kMinSpacing;
  for (int failures = 0; failures < kMaxFailures;) {
    Vector3r c;
    for (int k = 0; k < 3; ++k) c[k] = rng.uniform(kBoxLow, kBoxHigh);
    const bool free =
        std::all_of(out.begin(), out.end(), [&](const Vector3r& n) { return (n - c).squaredNorm() >= minSq; });
    if (free) {
      out.push_back(c);
      failures = 0;
    } else {
      ++failures;
    }
  }
  return out;
}

std::vector<Vector3r> VoronoiCell::cell(const std::vector<Vector3r>& nuclei) {
  // The cell is the intersection of half-spaces a . y <= b, y = x - n0 (b > 0: n0 is
  // inside each): a_j = n_j - n0, b_j = |a_j|^2 / 2 for the bisector planes, +-e_k and
  // (box half-width) for the box. Polar duality about n0: half-space (a, b) <-> point a/b;
  // the facets of the dual points' hull are the cell's vertices (the facet plane
  // {z : z . x = 1} gives vertex x), and dual points inside that hull are redundant planes.
  const Vector3r n0 = nuclei.front();
  std::vector<Vector3r> dual;
  for (int k = 0; k < 3; ++k) {
    Vector3r e = Vector3r::Zero();
    e[k] = 1;
    dual.push_back(e / (kBoxHigh - n0[k]));
    dual.push_back(-e / (n0[k] - kBoxLow));
  }
  for (std::size_t j = 1; j < nuclei.size(); ++j) {
    const Vector3r a = nuclei[j] - n0;
    dual.push_back(a / (0.5 * a.squaredNorm()));
  }
  const ConvexHull hull = ConvexHull::of(dual);
  std::vector<Vector3r> out;
  // Coplanar dual facets (four planes through one vertex) give one vertex several times,
  // each rounded differently: merged well above the rounding, far below any real edge.
  const Real tol = 1e-9 * (kBoxHigh - kBoxLow);
  for (const auto& t : hull.triangles) {
    const Vector3r& p = hull.vertices[static_cast<std::size_t>(t[0])];
    const Vector3r n =
        (hull.vertices[static_cast<std::size_t>(t[1])] - p).cross(hull.vertices[static_cast<std::size_t>(t[2])] - p);
    const Vector3r x = n / n.dot(p) + n0;
    if (std::none_of(out.begin(), out.end(), [&](const Vector3r& y) { return (y - x).norm() <= tol; }))
      out.push_back(x);
  }
  return out;
}

std::vector<Vector3r> VoronoiCell::randomPolyhedron(const Vector3r& extent, std::uint64_t seed) {
  std::vector<Vector3r> v = cell(nuclei(seed));
  for (auto& x : v) x = x.cwiseProduct(extent);
  return v;
}

}  // namespace sudodem

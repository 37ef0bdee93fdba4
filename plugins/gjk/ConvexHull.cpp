// SPDX-License-Identifier: GPL-3.0-or-later
#include "ConvexHull.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

namespace sudodem {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

/// Refuses point sets that do not span space before CGAL sees them: its hull of coplanar
/// points is a flat polygon, which has no volume and no inside.
void checkSpansSpace(const std::vector<Vector3r>& p, Real relativeFlatness) {
  if (p.size() < 4) {
    throw std::invalid_argument("a polyhedron needs at least 4 points that do not lie in one plane, got " +
                                std::to_string(p.size()) + " point" + (p.size() == 1 ? "" : "s"));
  }
  // Farthest point from p0, then from the line, then from the plane: the extent in each
  // successive dimension.
  std::size_t a = 0, b = 0, c = 0, e = 0;
  Real best = -1;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Real d = (p[i] - p[a]).squaredNorm();
    if (d > best) best = d, b = i;
  }
  const Real size = std::sqrt(best);
  if (!(size > 0)) throw std::invalid_argument("the points of a polyhedron all coincide");
  const Vector3r u = (p[b] - p[a]) / size;
  best = -1;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vector3r r = p[i] - p[a];
    const Real d = (r - r.dot(u) * u).squaredNorm();
    if (d > best) best = d, c = i;
  }
  if (!(std::sqrt(best) > relativeFlatness * size))
    throw std::invalid_argument("the points of a polyhedron lie on one line");
  const Vector3r n = (p[b] - p[a]).cross(p[c] - p[a]).normalized();
  best = -1;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Real d = std::abs(n.dot(p[i] - p[a]));
    if (d > best) best = d, e = i;
  }
  (void)e;
  if (!(best > relativeFlatness * size)) throw std::invalid_argument("the points of a polyhedron lie in one plane");
}

/// The hull's triangles in an order and triangulation that depend on the vertices alone.
/// CGAL's face order, and its choice of diagonals in a facet of more than three coplanar
/// vertices, follow its internal (address-ordered) containers, so they can change with the
/// memory layout of the process; sums over the triangles (volume, centroid, inertia) then
/// differ in the last bits, and the same polyhedron would not be bit-identical from run to
/// run. Coplanar triangles are merged into their facet polygon, which is fanned from its
/// lowest-numbered vertex in angular order; the triangles are sorted.
std::vector<std::array<int, 3>> canonicalTriangles(const std::vector<Vector3r>& v,
                                                   const std::vector<std::array<int, 3>>& in) {
  const auto P = [&](int i) -> const Vector3r& { return v[static_cast<std::size_t>(i)]; };
  Real size = 0;
  for (const auto& x : v) size = std::max(size, (x - v.front()).norm());
  const Real tol = 1e-9 * size;
  std::vector<Vector3r> normal(in.size());
  for (std::size_t t = 0; t < in.size(); ++t)
    normal[t] = (P(in[t][1]) - P(in[t][0])).cross(P(in[t][2]) - P(in[t][0])).normalized();
  std::vector<int> facetOf(in.size(), -1);
  std::vector<std::array<int, 3>> out;
  for (std::size_t t = 0; t < in.size(); ++t) {
    if (facetOf[t] >= 0) continue;
    facetOf[t] = static_cast<int>(t);
    // Every triangle whose vertices all lie in this triangle's plane (and faces the same way).
    std::vector<int> verts(in[t].begin(), in[t].end());
    for (std::size_t u = t + 1; u < in.size(); ++u) {
      if (facetOf[u] >= 0 || normal[u].dot(normal[t]) < 0.5) continue;
      bool coplanar = true;
      for (int k : in[u]) coplanar = coplanar && std::abs(normal[t].dot(P(k) - P(in[t][0]))) <= tol;
      if (!coplanar) continue;
      facetOf[u] = static_cast<int>(t);
      verts.insert(verts.end(), in[u].begin(), in[u].end());
    }
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    if (verts.size() == 3) {
      // Keep the outward orientation, lowest index first.
      std::array<int, 3> tri = in[t];
      std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
      out.push_back(tri);
      continue;
    }
    // Angular order about the facet's vertex mean, counter-clockwise seen from outside.
    const Vector3r& n = normal[t];
    Vector3r c = Vector3r::Zero();
    for (int k : verts) c += P(k);
    c /= static_cast<Real>(verts.size());
    const Vector3r e1 = (P(verts.front()) - c).normalized(), e2 = n.cross(e1);
    std::vector<std::pair<Real, int>> ring;
    for (int k : verts) ring.emplace_back(std::atan2((P(k) - c).dot(e2), (P(k) - c).dot(e1)), k);
    std::sort(ring.begin(), ring.end());
    const auto first = std::find_if(ring.begin(), ring.end(), [&](const auto& r) { return r.second == verts.front(); });
    std::rotate(ring.begin(), first, ring.end());
    for (std::size_t k = 1; k + 1 < ring.size(); ++k)
      out.push_back({ring[0].second, ring[k].second, ring[k + 1].second});
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

ConvexHull ConvexHull::of(const std::vector<Vector3r>& points, Real relativeFlatness) {
  checkSpansSpace(points, relativeFlatness);
  std::vector<Point> in;
  in.reserve(points.size());
  for (const auto& q : points) in.emplace_back(q[0], q[1], q[2]);
  Mesh mesh;
  CGAL::convex_hull_3(in.begin(), in.end(), mesh);

  // The hull's vertices carry the input coordinates exactly: find each one's first input
  // index, so that the vertex order (and the tie-breaking of support vertices) follows the
  // input, not CGAL's internal order.
  std::map<std::tuple<Real, Real, Real>, std::size_t> firstIndex;
  for (std::size_t i = points.size(); i-- > 0;) firstIndex[{points[i][0], points[i][1], points[i][2]}] = i;
  std::vector<std::pair<std::size_t, Mesh::Vertex_index>> order;
  for (auto v : mesh.vertices()) {
    const Point& q = mesh.point(v);
    const auto it = firstIndex.find({q.x(), q.y(), q.z()});
    if (it == firstIndex.end()) throw std::logic_error("convex hull returned a point not in the input");
    order.emplace_back(it->second, v);
  }
  std::sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.first < y.first; });

  ConvexHull h;
  h.inputToVertex.assign(points.size(), -1);
  std::vector<int> meshToHull(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), -1);
  for (const auto& [inputIndex, v] : order) {
    const int k = static_cast<int>(h.vertices.size());
    meshToHull[static_cast<std::size_t>(v.idx())] = k;
    h.inputToVertex[inputIndex] = k;
    h.vertices.push_back(points[inputIndex]);
  }
  // Duplicates of an extreme point map to the same vertex.
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto it = firstIndex.find({points[i][0], points[i][1], points[i][2]});
    h.inputToVertex[i] = h.inputToVertex[it->second];
  }
  std::vector<std::array<int, 3>> cgalTriangles;
  for (auto f : mesh.faces()) {
    std::array<int, 3> t{};
    int n = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (n < 3) t[static_cast<std::size_t>(n)] = meshToHull[static_cast<std::size_t>(v.idx())];
      ++n;
    }
    if (n != 3) throw std::logic_error("convex hull returned a face that is not a triangle");
    cgalTriangles.push_back(t);
  }
  h.triangles = canonicalTriangles(h.vertices, cgalTriangles);
  // Neighbours along the edges of the canonical triangles (so they too do not depend on
  // CGAL's internal order).
  std::vector<std::vector<int>> nb(h.vertices.size());
  for (const auto& t : h.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      nb[static_cast<std::size_t>(a)].push_back(b);
      nb[static_cast<std::size_t>(b)].push_back(a);
    }
  }
  h.neighbourStart.push_back(0);
  for (auto& list : nb) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    h.neighbours.insert(h.neighbours.end(), list.begin(), list.end());
    h.neighbourStart.push_back(static_cast<int>(h.neighbours.size()));
  }
  return h;
}

}  // namespace sudodem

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
  for (auto f : mesh.faces()) {
    std::array<int, 3> t{};
    int n = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (n < 3) t[static_cast<std::size_t>(n)] = meshToHull[static_cast<std::size_t>(v.idx())];
      ++n;
    }
    if (n != 3) throw std::logic_error("convex hull returned a face that is not a triangle");
    h.triangles.push_back(t);
  }
  std::vector<std::vector<int>> nb(h.vertices.size());
  for (auto e : mesh.edges()) {
    const int a = meshToHull[static_cast<std::size_t>(mesh.vertex(e, 0).idx())];
    const int b = meshToHull[static_cast<std::size_t>(mesh.vertex(e, 1).idx())];
    nb[static_cast<std::size_t>(a)].push_back(b);
    nb[static_cast<std::size_t>(b)].push_back(a);
  }
  h.neighbourStart.push_back(0);
  for (auto& list : nb) {
    std::sort(list.begin(), list.end());
    h.neighbours.insert(h.neighbours.end(), list.begin(), list.end());
    h.neighbourStart.push_back(static_cast<int>(h.neighbours.size()));
  }
  return h;
}

}  // namespace sudodem

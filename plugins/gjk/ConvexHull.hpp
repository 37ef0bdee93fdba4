// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <vector>

#include "sudodem/Types.hpp"

namespace sudodem {

/// The convex hull of a point set (CGAL::convex_hull_3), as the polyhedron shapes need it:
/// the extreme points in the order they first appear in the input, outward triangles, and
/// every vertex's neighbours along the hull's edges (for climbing to a support vertex).
struct ConvexHull {
  std::vector<Vector3r> vertices;
  /// Outward (counter-clockwise seen from outside) triangles; coplanar facets are triangulated.
  std::vector<std::array<int, 3>> triangles;
  /// Neighbours of vertex i: neighbours[neighbourStart[i] .. neighbourStart[i + 1]).
  std::vector<int> neighbourStart, neighbours;
  /// For each input point, its index among the hull vertices, or -1 (not extreme).
  std::vector<int> inputToVertex;

  /// Throws std::invalid_argument when the points do not span three dimensions (fewer than
  /// four points, or all within `relativeFlatness` times their extent of one plane).
  static ConvexHull of(const std::vector<Vector3r>& points, Real relativeFlatness = 1e-9);
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "ExtrudedOutline.hpp"

#include <stdexcept>

namespace sudodem {

SurfaceMesh extrudedOutline(const std::vector<Vector3r>& outline, Real thickness) {
  const int m = static_cast<int>(outline.size());
  if (m < 3) throw std::invalid_argument("extrudedOutline: an outline needs at least 3 points");
  const Real h = thickness / 2;
  SurfaceMesh mesh;
  mesh.vertices.reserve(2 * m + 2);
  for (const auto& p : outline) mesh.vertices.emplace_back(p.x(), p.y(), -h);
  for (const auto& p : outline) mesh.vertices.emplace_back(p.x(), p.y(), h);
  const int bottom = 2 * m, top = 2 * m + 1;
  mesh.vertices.emplace_back(0, 0, -h);
  mesh.vertices.emplace_back(0, 0, h);
  mesh.triangles.reserve(4 * m);
  for (int i = 0; i < m; ++i) {
    const int j = (i + 1) % m;
    // Side quad b_i b_j t_j t_i: the outline runs counter-clockwise about +z, so
    // tangent x z points outward.
    mesh.triangles.push_back({i, j, m + j});
    mesh.triangles.push_back({i, m + j, m + i});
    mesh.triangles.push_back({top, m + i, m + j});
    mesh.triangles.push_back({bottom, j, i});
  }
  return mesh;
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/SurfaceMesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

#include "sudodem/ConvexShape.hpp"

namespace sudodem {

namespace {

/// The unit directions of an icosahedron with each edge cut into k parts, and its outward
/// triangles. Vertices on the icosahedron's edges are numbered once per edge (not found by
/// comparing coordinates), so neighbouring faces share them exactly.
struct Icosphere {
  std::vector<Vector3r> dirs;
  std::vector<std::array<int, 3>> triangles;

  explicit Icosphere(int k) {
    const Real phi = (1 + std::sqrt(Real(5))) / 2;
    std::vector<Vector3r> corner;
    for (Real s1 : {-1.0, 1.0}) {
      for (Real s2 : {-1.0, 1.0}) {
        corner.emplace_back(0, s1, s2 * phi);
        corner.emplace_back(s1, s2 * phi, 0);
        corner.emplace_back(s2 * phi, 0, s1);
      }
    }
    // Faces: the triples at edge length 2, turned outward.
    std::vector<std::array<int, 3>> faces;
    auto adjacent = [&](int a, int b) { return std::abs((corner[a] - corner[b]).norm() - 2) < 1e-9; };
    for (int a = 0; a < 12; ++a) {
      for (int b = a + 1; b < 12; ++b) {
        if (!adjacent(a, b)) continue;
        for (int c = b + 1; c < 12; ++c) {
          if (!adjacent(a, c) || !adjacent(b, c)) continue;
          const bool outward = (corner[b] - corner[a]).cross(corner[c] - corner[a]).dot(corner[a]) > 0;
          faces.push_back(outward ? std::array<int, 3>{a, b, c} : std::array<int, 3>{a, c, b});
        }
      }
    }
    for (const auto& c : corner) dirs.push_back(c.normalized());
    // Interior points of each edge, listed from its lower to its higher corner.
    std::map<std::pair<int, int>, int> edgeStart;
    auto edgePoint = [&](int u, int v, int t) {  // t of k from u towards v, 0 < t < k
      const bool forward = u < v;
      const auto key = forward ? std::pair{u, v} : std::pair{v, u};
      auto it = edgeStart.find(key);
      if (it == edgeStart.end()) {
        it = edgeStart.emplace(key, static_cast<int>(dirs.size())).first;
        for (int i = 1; i < k; ++i) {
          const Real w = static_cast<Real>(i) / k;
          dirs.push_back(((1 - w) * corner[key.first] + w * corner[key.second]).normalized());
        }
      }
      return it->second + (forward ? t : k - t) - 1;
    };
    for (const auto& f : faces) {
      const int a = f[0], b = f[1], c = f[2];
      // Grid point (i, j): a + i/k (b - a) + j/k (c - a), i + j <= k.
      std::vector<int> idx(static_cast<std::size_t>((k + 1) * (k + 1)), -1);
      auto at = [&](int i, int j) -> int& { return idx[static_cast<std::size_t>(i * (k + 1) + j)]; };
      for (int i = 0; i <= k; ++i) {
        for (int j = 0; i + j <= k; ++j) {
          int v = 0;
          if (i == 0 && j == 0) {
            v = a;
          } else if (i == k) {
            v = b;
          } else if (j == k) {
            v = c;
          } else if (j == 0) {
            v = edgePoint(a, b, i);
          } else if (i == 0) {
            v = edgePoint(a, c, j);
          } else if (i + j == k) {
            v = edgePoint(b, c, j);
          } else {
            v = static_cast<int>(dirs.size());
            const Vector3r p = corner[a] + (static_cast<Real>(i) / k) * (corner[b] - corner[a]) +
                               (static_cast<Real>(j) / k) * (corner[c] - corner[a]);
            dirs.push_back(p.normalized());
          }
          at(i, j) = v;
        }
      }
      for (int i = 0; i < k; ++i) {
        for (int j = 0; i + j < k; ++j) {
          triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
          if (i + j + 1 < k) triangles.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
        }
      }
    }
  }
};

/// The icosphere of a resolution, made once per process (every shape of a scene asks for
/// the same one).
const Icosphere& icosphere(int k) {
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<const Icosphere>> made;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = made[k];
  if (!slot) slot = std::make_unique<const Icosphere>(k);
  return *slot;
}

void checkResolution(int resolution) {
  if (resolution < 1 || resolution > 256) {
    throw std::invalid_argument("SurfaceMesh: resolution must be in 1..256, not " + std::to_string(resolution));
  }
}

/// Merges points closer than about `tol` (a grid of that spacing; identical points, which
/// is what a polytope's support gives, always merge). Returns each input's new index.
std::vector<int> mergePoints(const std::vector<Vector3r>& in, Real tol, std::vector<Vector3r>& out) {
  struct KeyHash {
    std::size_t operator()(const std::array<long long, 3>& k) const {
      return static_cast<std::size_t>(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
    }
  };
  std::unordered_map<std::array<long long, 3>, int, KeyHash> seen;
  std::vector<int> index(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    const std::array<long long, 3> key = {std::llround(in[i].x() / tol), std::llround(in[i].y() / tol),
                                          std::llround(in[i].z() / tol)};
    auto [it, added] = seen.try_emplace(key, static_cast<int>(out.size()));
    if (added) out.push_back(in[i]);
    index[i] = it->second;
  }
  return index;
}

SurfaceMesh flatOutline(const ConvexShape& shape, int resolution, Real dilation, Real tol) {
  const int m = 12 * resolution;
  std::vector<Vector3r> ring;
  for (int i = 0; i < m; ++i) {
    const Real a = 2 * std::numbers::pi * i / m;
    const Vector3r n(std::cos(a), std::sin(a), 0);
    Real h = 0;
    Vector3r p = shape.supportPoint(n, h, nullptr) + dilation * n;
    p.z() = 0;
    if (!ring.empty() && (p - ring.back()).norm() <= tol) continue;
    ring.push_back(p);
  }
  while (ring.size() > 1 && (ring.front() - ring.back()).norm() <= tol) ring.pop_back();
  SurfaceMesh mesh;
  if (ring.size() < 3) return mesh;
  Vector3r centre = Vector3r::Zero();
  for (const auto& p : ring) centre += p;
  mesh.vertices.push_back(centre / static_cast<Real>(ring.size()));
  mesh.vertices.insert(mesh.vertices.end(), ring.begin(), ring.end());
  const int r = static_cast<int>(ring.size());
  for (int i = 0; i < r; ++i) mesh.triangles.push_back({0, 1 + i, 1 + (i + 1) % r});
  return mesh;
}

/// The surface point on the ray from the body's centre along unit u: where the inside
/// function reaches 1, between the inscribed ball and the support plane, found by the
/// Illinois variant of regula falsi on ln F against ln t (exactly linear for the
/// homogeneous inside functions of superellipsoids, so a few steps suffice).
Vector3r radialPoint(const ConvexShape& shape, const Vector3r& u, Real inner) {
  Real hi = shape.supportValue(u);
  Real lo = std::min(inner, 0.5 * hi);
  Real fhi = std::log(shape.insideFunction(hi * u));
  Real flo = std::log(shape.insideFunction(lo * u));
  if (!(fhi >= 0)) return hi * u;  // rounding: the support plane's point is on the surface
  if (!(flo < 0) || !std::isfinite(flo)) return hi * u;
  Real a = std::log(lo), b = std::log(hi);
  int side = 0;
  for (int it = 0; it < 60 && b - a > 1e-13; ++it) {
    const Real c = (a * fhi - b * flo) / (fhi - flo);
    const Real fc = std::log(shape.insideFunction(std::exp(c) * u));
    if (!std::isfinite(fc)) break;
    if (std::abs(fc) < 1e-12) return std::exp(c) * u;  // F within 1e-12 of 1
    if (fc > 0) {
      b = c, fhi = fc;
      if (side == 1) flo /= 2;
      side = 1;
    } else {
      a = c, flo = fc;
      if (side == -1) fhi /= 2;
      side = -1;
    }
  }
  return std::exp((a * fhi - b * flo) / (fhi - flo)) * u;
}

}  // namespace

SurfaceMesh SurfaceMesh::fromSupport(const ConvexShape& shape, int resolution, Real dilation) {
  checkResolution(resolution);
  // The shape's extent along the axes sets the scale of "coincident" and "flat".
  Real extent = 0, zExtent = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const Vector3r e = Vector3r::Unit(axis);
    const Real span = shape.supportValue(e) + shape.supportValue(-e);
    extent = std::max(extent, span);
    if (axis == 2) zExtent = span;
  }
  extent += 2 * dilation;
  if (!(extent > 0) || !std::isfinite(extent)) return {};
  const Real tol = 1e-9 * extent;
  if (zExtent <= 1e-12 * extent && dilation == 0) return flatOutline(shape, resolution, dilation, tol);

  const Icosphere& sphere = icosphere(resolution);
  std::vector<Vector3r> support;
  support.reserve(sphere.dirs.size());
  for (const auto& n : sphere.dirs) {
    Real h = 0;
    support.push_back(shape.supportPoint(n, h, nullptr) + dilation * n);
  }
  SurfaceMesh mesh;
  const std::vector<int> index = mergePoints(support, tol, mesh.vertices);
  if (static_cast<int>(mesh.vertices.size()) <= kHullPoints) return hullOf(mesh.vertices, 1e-7 * extent);
  for (const auto& t : sphere.triangles) {
    const std::array<int, 3> u = {index[static_cast<std::size_t>(t[0])], index[static_cast<std::size_t>(t[1])],
                                  index[static_cast<std::size_t>(t[2])]};
    if (u[0] == u[1] || u[1] == u[2] || u[0] == u[2]) continue;
    mesh.triangles.push_back(u);
  }
  // Merged points (a cylinder's rim, a cone's tip) keep the support's mesh: moving them
  // apart again would open the triangles dropped above.
  if (dilation != 0 || mesh.vertices.size() != support.size() || !(shape.inscribedRadius() > 0)) return mesh;
  // Normals bunch at a flat-sided shape's edges and a pointed one's tips, leaving the faces
  // and flanks coarse; rays evenly spaced from the centre do the opposite. Each vertex is
  // where the ray halfway between the two directions meets the surface (inside function
  // 1): this halves the gap of either alone for the superellipsoids measured in
  // plugins/output-vtk/tests/SurfaceMeshTest.cpp.
  const Real inner = shape.inscribedRadius();
  for (std::size_t i = 0; i < support.size(); ++i) {
    const Real len = support[i].norm();
    if (!(len > 0)) continue;
    mesh.vertices[static_cast<std::size_t>(index[i])] =
        radialPoint(shape, (sphere.dirs[i] + support[i] / len).normalized(), inner);
  }
  return mesh;
}

Real SurfaceMesh::relativeTolerance(int resolution) {
  checkResolution(resolution);
  const Icosphere sphere(resolution);
  // The flat triangle is farthest from the sphere at its circumcentre, at the distance of
  // its plane from the centre.
  Real nearest = 1;
  for (const auto& t : sphere.triangles) {
    const Vector3r& a = sphere.dirs[static_cast<std::size_t>(t[0])];
    const Vector3r n = (sphere.dirs[static_cast<std::size_t>(t[1])] - a)
                           .cross(sphere.dirs[static_cast<std::size_t>(t[2])] - a)
                           .normalized();
    nearest = std::min(nearest, std::abs(n.dot(a)));
  }
  return 1 - nearest;
}

SurfaceMesh SurfaceMesh::hullOf(const std::vector<Vector3r>& points, Real tolerance) {
  const int n = static_cast<int>(points.size());
  if (n > kHullPoints) throw std::invalid_argument("SurfaceMesh::hullOf: too many points");
  struct Plane {
    Vector3r normal;
    Real offset;
  };
  std::vector<Plane> planes;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      for (int k = j + 1; k < n; ++k) {
        Vector3r nrm = (points[j] - points[i]).cross(points[k] - points[i]);
        const Real len = nrm.norm();
        if (!(len > tolerance * ((points[j] - points[i]).norm() + (points[k] - points[i]).norm()))) continue;
        nrm /= len;
        const Real d = nrm.dot(points[i]);
        bool above = false, below = false;
        for (int m = 0; m < n && !(above && below); ++m) {
          const Real s = nrm.dot(points[m]) - d;
          if (s > tolerance) above = true;
          if (s < -tolerance) below = true;
        }
        if (above && below) continue;
        Plane p{above ? Vector3r(-nrm) : nrm, above ? -d : d};
        const bool known = std::any_of(planes.begin(), planes.end(), [&](const Plane& q) {
          return q.normal.dot(p.normal) > 1 - 1e-9 && std::abs(q.offset - p.offset) <= tolerance;
        });
        if (!known) planes.push_back(p);
      }
    }
  }
  SurfaceMesh mesh;
  std::vector<int> used(points.size(), -1);
  auto vertex = [&](int i) {
    if (used[static_cast<std::size_t>(i)] < 0) {
      used[static_cast<std::size_t>(i)] = static_cast<int>(mesh.vertices.size());
      mesh.vertices.push_back(points[static_cast<std::size_t>(i)]);
    }
    return used[static_cast<std::size_t>(i)];
  };
  for (const auto& p : planes) {
    std::vector<int> face;
    Vector3r centre = Vector3r::Zero();
    for (int m = 0; m < n; ++m) {
      if (std::abs(p.normal.dot(points[static_cast<std::size_t>(m)]) - p.offset) <= tolerance) {
        face.push_back(m);
        centre += points[static_cast<std::size_t>(m)];
      }
    }
    if (face.size() < 3) continue;
    centre /= static_cast<Real>(face.size());
    const Vector3r u = (points[static_cast<std::size_t>(face[0])] - centre).normalized();
    const Vector3r w = p.normal.cross(u);
    std::vector<std::pair<Real, int>> around;
    for (int m : face) {
      const Vector3r r = points[static_cast<std::size_t>(m)] - centre;
      around.emplace_back(std::atan2(r.dot(w), r.dot(u)), m);
    }
    std::sort(around.begin(), around.end());
    for (std::size_t m = 1; m + 1 < around.size(); ++m) {
      const Vector3r& a = points[static_cast<std::size_t>(around[0].second)];
      const Vector3r& b = points[static_cast<std::size_t>(around[m].second)];
      const Vector3r& c = points[static_cast<std::size_t>(around[m + 1].second)];
      if ((b - a).cross(c - a).norm() <= tolerance * tolerance) continue;
      mesh.triangles.push_back({vertex(around[0].second), vertex(around[m].second), vertex(around[m + 1].second)});
    }
  }
  return mesh;
}

}  // namespace sudodem

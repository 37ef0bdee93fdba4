// SPDX-License-Identifier: GPL-3.0-or-later
#include "GJKPolyhedron.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Eigenvalues>

#include "ConvexHull.hpp"
#include "VoronoiCell.hpp"

namespace sudodem {

void GJKPolyhedron::declare(Declaration<GJKPolyhedron>& d) {
  d.json("vertices", &GJKPolyhedron::vertices, nlohmann::json::array(),
         "points [[x, y, z], ...] whose convex hull is the core (at least 4, not in one plane; points inside "
         "the hull are dropped); empty: a random Voronoi cell (see extent, seed)");
  d.vector3("extent", &GJKPolyhedron::extent, {0, 0, 0},
            "random polyhedron only: componentwise scale of the Voronoi cell, which lies in the box "
            "[2.5, 7.5]^3 (each > 0); ignored when vertices are given")
      .units("m");
  d.integer("seed", &GJKPolyhedron::seed, 0, "random polyhedron only: seed of its random sequential addition").min(0);
  declareMargin(d);
}

namespace {

/// The pieces of the covariance C = integral of x x^T dV of one tetrahedron (0, a, b, c):
/// C = V/20 (a a^T + b b^T + c c^T + s s^T), s = a + b + c. Its entries are Tonon's (2004)
/// closed forms for the tetrahedron's moments and products of inertia (I = tr(C) 1 - C).
struct Moments {
  Real volume = 0;
  Vector3r first = Vector3r::Zero();  ///< integral of x dV
  Matrix3r second = Matrix3r::Zero();
};

Moments hullMoments(const std::vector<Vector3r>& v, const std::vector<std::array<int, 3>>& triangles,
                    const Vector3r& origin) {
  Moments m;
  for (const auto& t : triangles) {
    const Vector3r a = v[static_cast<std::size_t>(t[0])] - origin, b = v[static_cast<std::size_t>(t[1])] - origin,
                   c = v[static_cast<std::size_t>(t[2])] - origin;
    const Real vol = a.dot(b.cross(c)) / 6;  // outward triangles: positive for an inner origin
    const Vector3r s = a + b + c;
    m.volume += vol;
    m.first += vol * s / 4;
    m.second += vol / 20 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  return m;
}

std::vector<Vector3r> parseVertices(const nlohmann::json& j) {
  if (!j.is_array()) throw ParamError("/vertices", "vertices must be a list of [x, y, z] points");
  std::vector<Vector3r> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const auto& p = j[i];
    const std::string ptr = "/vertices/" + std::to_string(i);
    if (!p.is_array() || p.size() != 3) throw ParamError(ptr, "a vertex is a list of three numbers [x, y, z]");
    Vector3r x;
    for (std::size_t k = 0; k < 3; ++k) {
      if (!p[k].is_number()) throw ParamError(ptr + "/" + std::to_string(k), "a vertex coordinate must be a number");
      x[static_cast<Eigen::Index>(k)] = p[k].get<Real>();
      if (!std::isfinite(x[static_cast<Eigen::Index>(k)]))
        throw ParamError(ptr + "/" + std::to_string(k), "a vertex coordinate must be finite");
    }
    out.push_back(x);
  }
  return out;
}

}  // namespace

void GJKPolyhedron::configure() {
  checkMargin();
  std::vector<Vector3r> points;
  const char* pointer = "/vertices";
  if (vertices.is_array() && vertices.empty()) {
    for (int k = 0; k < 3; ++k) {
      if (!(extent[k] > 0) || !std::isfinite(extent[k])) {
        throw ParamError("/extent", "a random polyhedron (no vertices given) needs extent > 0 in every component");
      }
    }
    if (seed < 0) throw ParamError("/seed", "seed must be >= 0");
    points = VoronoiCell::randomPolyhedron(extent, static_cast<std::uint64_t>(seed));
    pointer = "/extent";
  } else {
    points = parseVertices(vertices);
  }
  ConvexHull hull;
  try {
    hull = ConvexHull::of(points);
  } catch (const std::invalid_argument& e) {
    throw ParamError(pointer, e.what());
  }

  // Moments about the mean of the hull vertices (inside the hull: well-conditioned sums),
  // then about the centroid.
  Vector3r mean = Vector3r::Zero();
  for (const auto& x : hull.vertices) mean += x;
  mean /= static_cast<Real>(hull.vertices.size());
  const Moments m = hullMoments(hull.vertices, hull.triangles, mean);
  if (!(m.volume > 0)) throw ParamError(pointer, "the convex hull of the points has no volume");
  volume_ = m.volume;
  const Vector3r c = m.first / m.volume;
  inputCentroid_ = mean + c;
  const Matrix3r cov = m.second - m.volume * c * c.transpose();
  inputInertia_ = cov.trace() * Matrix3r::Identity() - cov;

  // As SudoDEM: a tensor whose products of inertia are negligible keeps the input axes
  // (a cube stays as given); otherwise its eigenvectors with a fixed sign convention.
  const Matrix3r& J = inputInertia_;
  Matrix3r Q = Matrix3r::Identity();
  if (std::abs(J(0, 1)) + std::abs(J(0, 2)) + std::abs(J(1, 2)) < 1e-5 * J.trace()) {
    unitMoments_ = J.diagonal();
  } else {
    const Eigen::SelfAdjointEigenSolver<Matrix3r> eig(J);
    unitMoments_ = eig.eigenvalues();
    Q = eig.eigenvectors();
    // Columns 0 and 1 with their largest-magnitude component positive (the first such
    // component on a tie), column 2 = col0 x col1: deterministic and right-handed.
    for (int k = 0; k < 2; ++k) {
      Eigen::Index i = 0;
      Q.col(k).cwiseAbs().maxCoeff(&i);
      if (Q(i, k) < 0) Q.col(k) = -Q.col(k);
    }
    Q.col(2) = Q.col(0).cross(Q.col(1));
  }
  principalFrame_ = Quaternionr(Q).normalized();

  verts_.clear();
  rMax_ = 0;
  for (const auto& x : hull.vertices) {
    verts_.push_back(Q.transpose() * (x - inputCentroid_));
    rMax_ = std::max(rMax_, verts_.back().norm());
  }
  nbStart_ = hull.neighbourStart;
  nb_ = hull.neighbours;

  // Facet planes, the triangles of one facet merged (same normal and offset to rounding).
  facets_.clear();
  rIn_ = std::numeric_limits<Real>::infinity();
  const Real tol = 1e-9;
  for (const auto& t : hull.triangles) {
    const Vector3r& a = verts_[static_cast<std::size_t>(t[0])];
    const Vector3r n = (verts_[static_cast<std::size_t>(t[1])] - a).cross(verts_[static_cast<std::size_t>(t[2])] - a);
    const Real len = n.norm();
    // A sliver of a triangulated facet has a normal of no accuracy; its plane is its neighbours'.
    if (!(len > 1e-12 * rMax_ * rMax_)) continue;
    Facet f{n / len, 0};
    f.offset = f.normal.dot(a);
    if (!(f.offset > 0)) continue;  // cannot happen for a centroid inside a solid hull
    const bool known = std::any_of(facets_.begin(), facets_.end(), [&](const Facet& g) {
      return (g.normal - f.normal).norm() <= tol && std::abs(g.offset - f.offset) <= tol * rMax_;
    });
    if (!known) facets_.push_back(f);
    rIn_ = std::min(rIn_, f.offset);
  }

  // Each facet's corners, in order of their angle about its centre: the faces that the
  // contact patch clips (merged coplanar triangles are one face).
  facetStart_.assign(1, 0);
  facetVerts_.clear();
  const Real onPlane = 1e-7 * rMax_;
  for (const auto& f : facets_) {
    std::vector<int> ids;
    Vector3r centre = Vector3r::Zero();
    for (int i = 0; i < static_cast<int>(verts_.size()); ++i) {
      if (std::abs(f.normal.dot(verts_[static_cast<std::size_t>(i)]) - f.offset) <= onPlane) {
        ids.push_back(i);
        centre += verts_[static_cast<std::size_t>(i)];
      }
    }
    centre /= static_cast<Real>(std::max<std::size_t>(ids.size(), 1));
    const Vector3r u = (verts_[static_cast<std::size_t>(ids.front())] - centre).normalized();
    const Vector3r w = f.normal.cross(u);
    std::vector<std::pair<Real, int>> byAngle;
    for (int i : ids) {
      const Vector3r x = verts_[static_cast<std::size_t>(i)] - centre;
      byAngle.emplace_back(std::atan2(x.dot(w), x.dot(u)), i);
    }
    std::sort(byAngle.begin(), byAngle.end());
    for (const auto& [angle, i] : byAngle) facetVerts_.push_back(i);
    facetStart_.push_back(static_cast<int>(facetVerts_.size()));
  }
}

std::vector<int> GJKPolyhedron::facetVertices(int f) const {
  const auto k = static_cast<std::size_t>(f);
  return {facetVerts_.begin() + facetStart_[k], facetVerts_.begin() + facetStart_[k + 1]};
}

void GJKPolyhedron::contactFeature(const Vector3r& n, Feature& out) const {
  std::size_t best = 0;
  Real bestCos = -2;
  for (std::size_t f = 0; f < facets_.size(); ++f) {
    const Real c = facets_[f].normal.dot(n);
    if (c > bestCos) bestCos = c, best = f;
  }
  const int size = facetStart_[best + 1] - facetStart_[best];
  if (bestCos > kFeatureCos) {
    out.count = 0;
    if (size > Feature::kMaxPoints) return;
    out.count = size;
    for (int m = 0; m < size; ++m)
      out.p[m] = verts_[static_cast<std::size_t>(facetVerts_[static_cast<std::size_t>(facetStart_[best] + m)])];
    return;
  }
  const int s = supportVertex(n, facetVerts_[static_cast<std::size_t>(facetStart_[best])]);
  const Vector3r& v = verts_[static_cast<std::size_t>(s)];
  out.count = 1;
  out.p[0] = v;
  // The edge from the support vertex that rises least along -n: nearly perpendicular to n,
  // it touches along its length.
  Real bestRise = -kFeatureSin;
  for (int k = nbStart_[static_cast<std::size_t>(s)]; k < nbStart_[static_cast<std::size_t>(s) + 1]; ++k) {
    const Vector3r& x = verts_[static_cast<std::size_t>(nb_[static_cast<std::size_t>(k)])];
    const Vector3r e = x - v;
    const Real rise = e.dot(n) / e.norm();
    if (rise > bestRise) {
      bestRise = rise;
      out.count = 2;
      out.p[1] = x;
    }
  }
}

MassProperties GJKPolyhedron::massProperties(Real density) const {
  MassProperties mp;
  mp.mass = density * volume_;
  mp.inertia = density * unitMoments_;
  mp.principalFrame = principalFrame_;
  return mp;
}

int GJKPolyhedron::supportVertex(const Vector3r& d, int start) const {
  const int n = static_cast<int>(verts_.size());
  int v = (start >= 0 && start < n) ? start : 0;
  Real best = d.dot(verts_[static_cast<std::size_t>(v)]);
  bool tie = false;
  for (;;) {
    int next = -1;
    Real nextVal = best;
    tie = false;
    for (int k = nbStart_[static_cast<std::size_t>(v)]; k < nbStart_[static_cast<std::size_t>(v) + 1]; ++k) {
      const int w = nb_[static_cast<std::size_t>(k)];
      const Real val = d.dot(verts_[static_cast<std::size_t>(w)]);
      if (val > nextVal) {
        nextVal = val;
        next = w;
      } else if (val == best) {
        tie = true;
      }
    }
    if (next < 0) break;
    v = next;
    best = nextVal;
  }
  if (tie) {
    // The maximum is attained on an edge or a face: the lowest index attaining it, found by
    // a scan (ties are rare away from axis-aligned directions), makes the answer independent
    // of where the climb started.
    for (int i = 0; i < n; ++i) {
      const Real val = d.dot(verts_[static_cast<std::size_t>(i)]);
      if (val > best) best = val, v = i;
      if (val == best && i < v) v = i;
    }
  }
  return v;
}

Vector3r GJKPolyhedron::supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const {
  const Vector3r& p = verts_[static_cast<std::size_t>(supportVertex(n, 0))];
  h = n.dot(p);
  if (J) J->setZero();
  return p;
}

Vector3r GJKPolyhedron::supportPointFrom(const Vector3r& d, int& hint) const {
  hint = supportVertex(d, hint);
  return verts_[static_cast<std::size_t>(hint)];
}

Real GJKPolyhedron::supportValue(const Vector3r& n) const {
  return n.dot(verts_[static_cast<std::size_t>(supportVertex(n, 0))]);
}

Real GJKPolyhedron::insideFunction(const Vector3r& x) const {
  Real f = -std::numeric_limits<Real>::infinity();
  for (const auto& p : facets_) f = std::max(f, p.normal.dot(x) / p.offset);
  return f;
}

std::vector<int> GJKPolyhedron::neighboursOf(int i) const {
  const auto k = static_cast<std::size_t>(i);
  return {nb_.begin() + nbStart_[k], nb_.begin() + nbStart_[k + 1]};
}

SurfaceMesh GJKPolyhedron::surfaceMesh(int resolution) const {
  if (margin > 0) return GJKParticle::surfaceMesh(resolution);
  SurfaceMesh mesh;
  mesh.vertices = verts_;
  for (int f = 0; f < static_cast<int>(facets_.size()); ++f) {
    const std::vector<int> v = facetVertices(f);
    for (std::size_t k = 1; k + 1 < v.size(); ++k) mesh.triangles.push_back({v[0], v[k], v[k + 1]});
  }
  return mesh;
}

}  // namespace sudodem

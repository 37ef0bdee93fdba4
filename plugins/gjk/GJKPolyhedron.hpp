// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>

#include <vector>

#include "GJKParticle.hpp"

namespace sudodem {

/// A convex polyhedron core: the convex hull of the given vertices (or, with none given, a
/// random Voronoi cell reproducible from `seed`, VoronoiCell.hpp), rounded by the margin.
///
/// The hull is moved to its centroid and turned to its principal axes: the body's `pos` is
/// the centroid of the hull, and massProperties().principalFrame is the principal frame in
/// the frame the vertices were given in, so that the body (orientation = scene `ori` times
/// that frame) appears turned as the vertices were given, centred on `pos`. The vertices
/// kept (hullVertices()) are in the principal frame.
///
/// Support vertices are found by climbing the hull's vertex graph from a hint (a greedy
/// climb on a convex polytope's graph ends at the global maximum of d . v); exact ties go
/// to the lowest vertex index, so the result does not depend on the hint.
class GJKPolyhedron final : public GJKParticle {
 public:
  static constexpr const char* kTypeName = "GJKPolyhedron";
  static constexpr const char* kTypeDoc =
      "GJK polyhedron: the convex hull of `vertices` (or a random Voronoi cell scaled by `extent`, "
      "reproducible from `seed`) rounded by `margin`; the body's position is the hull's centroid, exact "
      "volume and full inertia tensor turned to its principal axes.";
  using Super = GJKParticle;
  static void declare(Declaration<GJKPolyhedron>& d);
  void configure() override;

  /// [[x, y, z], ...] as given (free-form JSON, checked in configure()).
  nlohmann::json vertices = nlohmann::json::array();
  /// Scale of the random cell (only without vertices).
  Vector3r extent = Vector3r::Zero();
  long long seed = 0;

  Real volume() const override { return volume_; }
  MassProperties massProperties(Real density) const override;
  Real coreBoundingRadius() const override { return rMax_; }

  /// J = 0 (a vertex does not move with n).
  Vector3r supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const override;
  /// Climbs from `hint` (any value outside the vertex range starts at vertex 0) and writes
  /// the support vertex's index back.
  Vector3r supportPointFrom(const Vector3r& d, int& hint) const override;
  Real supportValue(const Vector3r& n) const override;
  Real supportBound(const Vector3r& n) const override { return supportValue(n); }
  /// The smallest distance from the centroid to a facet plane.
  Real inscribedRadius() const override { return rIn_; }
  /// max over the facet planes n_f . x = d_f of (n_f . x) / d_f: < 1 inside, 1 on the surface.
  Real insideFunction(const Vector3r& x) const override;

  /// The index of the support vertex in direction d (any length), climbing from `start`.
  int supportVertex(const Vector3r& d, int start) const;

  const std::vector<Vector3r>& hullVertices() const { return verts_; }  ///< principal frame
  const std::vector<Vector3r>& coreVertices() const override { return verts_; }
  /// Neighbours of vertex i along the hull's edges.
  std::vector<int> neighboursOf(int i) const;
  struct Facet {
    Vector3r normal;  ///< unit, outward (principal frame)
    Real offset;      ///< distance of the plane from the centroid (> 0)
  };
  const std::vector<Facet>& facets() const { return facets_; }
  /// The vertices of facet f in order around its outward normal.
  std::vector<int> facetVertices(int f) const;
  /// The facet whose normal is nearest n, the edge most nearly perpendicular to n at the
  /// support vertex, or that vertex.
  void contactFeature(const Vector3r& n, Feature& out) const override;
  /// Without a margin: the hull's own faces (exact, at any resolution); with one, the
  /// rounded surface sampled as for every GJK particle.
  SurfaceMesh surfaceMesh(int resolution) const override;
  /// The hull's centroid in the frame the vertices were given in.
  const Vector3r& inputCentroid() const { return inputCentroid_; }
  /// The inertia tensor per unit density about the centroid, in the input frame.
  const Matrix3r& inputInertia() const { return inputInertia_; }

 private:
  std::vector<Vector3r> verts_;
  std::vector<int> nbStart_, nb_;
  std::vector<Facet> facets_;
  std::vector<int> facetStart_, facetVerts_;  ///< facet f: facetVerts_[facetStart_[f] .. facetStart_[f + 1])
  Real volume_ = 0, rMax_ = 0, rIn_ = 0;
  Vector3r unitMoments_ = Vector3r::Zero();
  Quaternionr principalFrame_ = Quaternionr::Identity();
  Vector3r inputCentroid_ = Vector3r::Zero();
  Matrix3r inputInertia_ = Matrix3r::Zero();
};

}  // namespace sudodem

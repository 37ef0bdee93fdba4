// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <vector>

#include "sudodem/Types.hpp"

namespace sudodem {

class ConvexShape;

/// A closed triangle mesh of a shape's surface in the body frame (what the VTK output
/// draws). Triangles are counter-clockwise seen from outside; a flat (2D) shape is one
/// polygon in the x-y plane facing +z.
struct SurfaceMesh {
  std::vector<Vector3r> vertices;
  std::vector<std::array<int, 3>> triangles;

  /// The surface sampled from the support mapping, for any convex shape. The directions
  /// n of an icosahedron whose edges are cut into `resolution` = k parts (10 k^2 + 2
  /// directions, 20 k^2 triangles) go to their support points p(n) (plus `dilation` n: the
  /// shape rounded by a ball of that radius).
  ///  - Coincident support points are merged; when few are left (at most kHullPoints: a
  ///    polytope, whose directions fall on its vertices) the mesh is their convex hull,
  ///    face by face, rather than a heap of folded slivers.
  ///  - Otherwise the icosphere's triangles are kept (those whose points merged dropped).
  ///    Without dilation and merges, each vertex is moved along the surface to where the
  ///    ray from the centre halfway between n and p(n) meets it (inside function 1):
  ///    support points bunch at edges and tips, rays from the centre on faces and flanks.
  ///  - A shape whose support has no extent in z (a planar 2D shape) gives its outline
  ///    polygon at z = 0 facing +z, at 12 k directions of the x-y plane (a plugin with a
  ///    thickness overrides ConvexShape::surfaceMesh to extrude it).
  /// Every vertex lies on the surface and every triangle inside the shape (convexity).
  /// Tolerance: a sphere's mesh is within relativeTolerance(k) of its radius (0.78 % at
  /// k = 6); superellipsoids within a radial gap of 1 % (ellipsoids) to 4.1 % (example 1's
  /// shapes, eps 0.7 .. 1.6, aspect up to 2.5: 4.01 % measured by tests/paraview) and 4 %
  /// (eps 0.5 and 1.4) at k = 6, less than half
  /// that at k = 12 (measured in plugins/output-vtk/tests/SurfaceMeshTest.cpp).
  static SurfaceMesh fromSupport(const ConvexShape& shape, int resolution, Real dilation = 0);

  /// The largest distance of a sphere's mesh from the sphere, relative to its radius: 1 -
  /// cos of the largest angular circumradius of the icosphere's triangles (about 0.28 / k^2).
  static Real relativeTolerance(int resolution);

  /// Convex hull of a few points (at most kHullPoints; by testing every plane through three
  /// of them), each face fanned around its centre, outward. `tolerance`: a point within it
  /// of a plane counts as on the plane.
  static SurfaceMesh hullOf(const std::vector<Vector3r>& points, Real tolerance);

  static constexpr int kHullPoints = 96;
  /// The resolution VTK output and other users take when they have no reason to choose.
  static constexpr int kDefaultResolution = 6;
};

}  // namespace sudodem

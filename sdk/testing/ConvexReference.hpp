// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <vector>

#include "sudodem/Types.hpp"

/// Reference answers for convex polytopes, computed with CGAL, for the tests of shape
/// plugins (GJK/EPA contact, mass properties). A polytope is the convex hull of a point
/// set given in one frame (the scene's, say); the points need not be hull vertices.
/// The header is free of CGAL: the library SudoDEM::convex-reference holds it.
/// Installed as <prefix>/include/sudodem/testing/ConvexReference.hpp.
namespace sudodem::testing {

using PointSet = std::vector<Vector3r>;

struct DistanceResult {
  bool separated = false;  ///< the hulls are disjoint (distance > 0)
  Real distance = 0;       ///< Euclidean distance of the hulls, >= 0
  Real squaredDistance = 0;
  Vector3r pointA = Vector3r::Zero();  ///< a point of hull A nearest to hull B
  /// A point of hull B nearest to hull A; pointB - pointA realises the distance.
  Vector3r pointB = Vector3r::Zero();
  /// Unit (pointB - pointA) / distance, from A towards B; zero unless separated.
  Vector3r direction = Vector3r::Zero();
};

/// Distance of the convex hulls of A and B (each non-empty): CGAL::Polytope_distance_d, a
/// quadratic program solved in exact arithmetic on the doubles as given (converted
/// exactly); only the final conversion to double rounds (a few ulps). The nearest points
/// need not be unique (parallel faces): any pair the solver found.
DistanceResult distance(const PointSet& A, const PointSet& B);

struct PenetrationResult {
  /// The origin lies strictly inside the Minkowski difference A - B: the hulls overlap
  /// with a positive depth.
  bool overlapping = false;
  /// Smallest distance from the origin to a facet plane of A - B, signed: the penetration
  /// depth (> 0) when overlapping. Otherwise <= 0: minus the largest gap along a facet
  /// normal of A - B, a lower bound of the distance only (use distance() for that).
  Real depth = 0;
  /// Unit outward normal of that facet of A - B: from A towards B, the direction to move
  /// B (by depth) to separate it from A, as the contact normals of SudoDEM point.
  Vector3r normal = Vector3r::UnitX();
  /// Distinct facet planes that share the smallest distance (exactly; Double: within a
  /// few ulps): > 1 means the normal is not unique (two boxes overlapping equally along
  /// two axes).
  int nearestPlanes = 0;
  int facets = 0;  ///< triangles of the hull of the differences (0 for the small Double sets)
};

/// How penetration() computes.
enum class Arithmetic {
  /// Exact differences and facet planes (lazy exact kernel), the nearest facet chosen
  /// exactly; depth and normal rounded to double at the end.
  Exact,
  /// The differences rounded to double, the hull by exact predicates on them; each facet
  /// normal (in double) scored by the support value h_A(n) + h_B(-n) of the true A - B,
  /// which no direction brings below the depth: errors of a few ulps of the coordinates
  /// (a noisy normal of a sliver facet can only lose the minimum). Up to 12 points each, no
  /// hull: the normals of all point triples and the cross products of all point pairs of A
  /// and B are scored so (a superset of the facet normals of A - B); apart, the depth is
  /// then minus the largest gap along any of these, still at most the distance. About 20x
  /// faster than Exact for two boxes.
  Double
};

/// Penetration depth and normal of the convex hulls of A and B (A - B spanning a volume;
/// std::invalid_argument otherwise, not checked on the hull-free Double path): the facet of the hull of the differences
/// a - b (CGAL::convex_hull_3) nearest the origin. The cost grows with |A| |B| (all differences of hull vertices are
/// hulled), so sampled curved shapes should use at most a few hundred points each.
PenetrationResult penetration(const PointSet& A, const PointSet& B, Arithmetic arithmetic = Arithmetic::Exact);

struct MassProperties {
  Real volume = 0;
  Vector3r centroid = Vector3r::Zero();
  /// Inertia tensor about the centroid per unit density (multiply by the density), in
  /// the frame of the points: the full symmetric matrix (products of inertia with the
  /// minus sign, I_xy = -int x y dV).
  Matrix3r inertia = Matrix3r::Zero();
  int vertices = 0;  ///< vertices of the hull
};

/// Volume, centroid and inertia of the convex hull of the points (spanning a volume;
/// std::invalid_argument otherwise): the hull by CGAL::convex_hull_3 (exact predicates),
/// split into tetrahedra from an interior point, each integrated in closed form (Tonon
/// 2004, J. Math. Stat. 1(1):8-11) in double precision.
MassProperties massProperties(const PointSet& points);

/// A support mapping: the point of the shape farthest along a unit direction.
using SupportFunction = std::function<Vector3r(const Vector3r& unitDirection)>;

/// n > 0 unit directions spread evenly over the sphere (a Fibonacci lattice); `twist`
/// turns the lattice about z by that angle (a second set with another n and twist avoids
/// the first set's directions).
std::vector<Vector3r> fibonacciDirections(int n, Real twist = 0);

/// The support points of a curved shape in n Fibonacci directions: a polytope inscribed in
/// the shape (its hull lies inside), for the functions above.
PointSet hullOfSamples(const SupportFunction& support, int n);

/// How far the hull of `samples` lies inside the true shape: the largest
/// h_true(d) - max_p d . p over `checkDirections` Fibonacci directions (another lattice
/// than the samples'; 0 = 8 per sample). For convex bodies the sup of this over all d is
/// the Hausdorff distance of the two, so with eps_A, eps_B of two sampled shapes the true
/// answers satisfy: distance in [sampled - eps_A - eps_B, sampled], penetration depth in
/// [sampled, sampled + eps_A + eps_B]. A finite check set can miss the sup slightly: state
/// the tolerance with a margin (x 1.5, say).
Real samplingTolerance(const SupportFunction& support, const PointSet& samples, int checkDirections = 0);

/// The points mapped by x -> R x + pos (a body's local frame to the scene).
PointSet transformed(const PointSet& points, const Matrix3r& R, const Vector3r& pos);

}  // namespace sudodem::testing

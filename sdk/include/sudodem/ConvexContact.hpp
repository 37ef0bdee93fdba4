// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <atomic>
#include <cstdint>

#include "sudodem/ConvexShape.hpp"
#include "sudodem/EpaCache.hpp"
#include "sudodem/Types.hpp"

namespace sudodem {

/// Contact of two convex bodies given by support mappings, each rounded by a margin (the
/// body is its "core" ConvexShape dilated by a ball of radius `margin`): GJK for the
/// distance between the cores, EPA for the penetration of cores that overlap. Both
/// margins count: the rounded bodies touch when the cores are closer than
/// margin1 + margin2, and the depth is margin1 + margin2 - (core distance), or
/// margin1 + margin2 + (core penetration) when the cores overlap (the contact is kept
/// however deep; docs/shapes/gjk.md).
namespace convex {

/// A core shape placed in the scene: local -> global by R, then + pos.
struct PlacedShape {
  const ConvexShape* shape = nullptr;
  Vector3r pos = Vector3r::Zero();
  Matrix3r R = Matrix3r::Identity();
  Real margin = 0;  ///< rounding radius added to the core (>= 0)
  /// A length of the body (its bounding radius, say): the tolerances are relative to it.
  Real size = 1;

  /// Global support point of the core in the global direction d (any nonzero length);
  /// `hint` is passed to ConvexShape::supportPointFrom (polyhedra climb from it).
  Vector3r support(const Vector3r& d, int& hint) const;

  /// Optional: the global support points of two placed cores at once, pa of `a` along da and
  /// pb of `b` along db, equal to what support() gives for each (hints are not used). A
  /// plugin whose shapes evaluate two together faster than one after the other sets it (the
  /// superquadric plugin overlaps the two chains of powers); the routine calls it when both
  /// cores name the same function. Null (the default): support() one after the other.
  using PairSupport = void (*)(const PlacedShape& a, const Vector3r& da, const PlacedShape& b, const Vector3r& db,
                               Vector3r& pa, Vector3r& pb);
  PairSupport pairSupport = nullptr;
};

/// What a contact keeps between steps to start the next search where the last ended.
struct WarmStart {
  Vector3r direction = Vector3r::Zero();  ///< last separating / penetration direction (from 1 to 2), or zero
  int hint1 = -1, hint2 = -1;             ///< last support vertices of bodies 1 and 2 (polyhedra), or -1
  /// The last search's final simplex (GJK's, or the triangle of EPA's nearest face) as
  /// pairs of core points in the bodies' own frames: still points of the cores after the
  /// bodies moved, so the next search resumes from it (a contact that barely changed is
  /// then confirmed by one support pair). simplexSize 0: none (a new contact, or the last
  /// call ended apart or by a fallback). A warm start belongs to one pair of cores in one
  /// order (body 1, body 2).
  int simplexSize = 0;
  Vector3r local1[3] = {Vector3r::Zero(), Vector3r::Zero(), Vector3r::Zero()};
  Vector3r local2[3] = {Vector3r::Zero(), Vector3r::Zero(), Vector3r::Zero()};
};

struct Tolerances {
  /// GJK stops when the distance bound improves by less than this times the bodies' size.
  Real relative = 1e-9;
  int maxGjkIterations = 64;
  int maxEpaIterations = 96;
  /// Take the first support pair along the closest point of the warm start's simplex (moved
  /// with the bodies) instead of along the warm direction. For polytope cores whose touching
  /// features did not change, that pair meets the distance to rounding (the moved simplex
  /// spans the same face of the cores' difference however the bodies turned), and the search
  /// ends after one pair. Curved cores gain nothing from it; their answers move within the
  /// search's tolerance, which shifts the closest points tangentially by about
  /// sqrt(tolerance x radius of curvature), so they keep the warm direction by default.
  bool simplexFirst = false;
  /// A converged EPA answers with the least support overlap it saw and that direction (an
  /// overlap along a real direction, within the tolerance of the polytope's proven bound), as
  /// a resumed or capped EPA does, instead of the nearest face's distance and normal (the bound
  /// itself; the overlap along that face's normal may exceed it by more than the tolerance).
  /// False (the default) keeps the nearest face.
  bool leastOverlap = false;
};

/// Counters of the routine, summed over all calls of one functor; relaxed atomics, so that
/// the parallel interaction loop may share them. Only rare events are counted: a counter
/// touched by every call would bounce its cache line between the threads (a count of all
/// calls halved the two-thread speed of a dense packing). Reported by `sudodem-run --timing`.
struct Counters {
  std::atomic<std::int64_t> epa{0};                ///< cores overlapped: penetration by EPA
  std::atomic<std::int64_t> gjkIterationLimit{0};  ///< GJK stopped at maxGjkIterations (best bound used)
  /// EPA could not build or expand its polytope (degenerate): a fallback answer was used
  /// (the best face so far, or the least support overlap among a few directions when the
  /// cores' difference is flat)
  std::atomic<std::int64_t> epaFallback{0};
  /// EPA stopped at maxEpaIterations (round cores refine slowly: the polytope only
  /// approximates them): the least support overlap seen is used (the core overlap along
  /// its direction, an upper bound of the penetration)
  std::atomic<std::int64_t> epaIterationLimit{0};
};

struct Result {
  bool touching = false;
  /// Distance between the cores (>= 0), or minus their penetration depth when they overlap.
  Real coreDistance = 0;
  /// margin1 + margin2 - coreDistance: the overlap of the rounded bodies (> 0 when touching).
  Real depth = 0;
  Vector3r normal = Vector3r::UnitX();  ///< unit, from body 1 towards body 2
  Vector3r point1 = Vector3r::Zero();   ///< deepest point of rounded body 1 (on its surface, along +normal)
  Vector3r point2 = Vector3r::Zero();   ///< deepest point of rounded body 2 (along -normal)
  int iterations = 0;                   ///< GJK + EPA iterations
  bool usedEpa = false;
  bool resumed = false;   ///< EPA resumed from the cache's polytope (no GJK)
  bool fallback = false;  ///< a counted fallback gave this answer
};

/// The contact of a and b. `warm` is read (a zero direction: start from the centre line)
/// and updated for the next call; `counters` may be null. When the rounded bodies are
/// apart (result.touching false) only coreDistance, normal and the warm start are
/// meaningful, and coreDistance may be only a lower bound of the core distance: the search
/// stops as soon as a support pair proves the gap wider than margin1 + margin2 (a caller
/// that needs the exact distance of bodies apart passes margins larger than it).
/// Deterministic: the result depends only on the arguments. No heap allocation; the EPA
/// stage keeps its polytope on the stack (some 50 kB).
///
/// cache (optional): EPA's polytope of the last call on this pair. When it is given and not
/// empty, its vertices are placed again with the bodies; if every face still has the origin
/// strictly inside (the closed surface then surrounds the origin, and the nearest face plane
/// bounds the penetration from below as before), EPA continues from it (result.resumed);
/// otherwise, or when the continued EPA does not converge within maxEpaIterations, the call
/// proceeds as without a cache. Updated to the final polytope when EPA converged with at
/// most cacheVertices vertices, cleared otherwise.
Result contact(const PlacedShape& a, const PlacedShape& b, WarmStart& warm, const Tolerances& tol = {},
               Counters* counters = nullptr, EpaCache* cache = nullptr, int cacheVertices = 64);

/// True when the direction d (from a to b, any nonzero length) separates the rounded bodies
/// by the support values alone: the cheap test for the pairs the collider keeps that do
/// not touch, which the next step's warm direction usually proves again.
bool separatedAlong(const PlacedShape& a, const PlacedShape& b, const Vector3r& d, int& hint1, int& hint2);

}  // namespace convex
}  // namespace sudodem

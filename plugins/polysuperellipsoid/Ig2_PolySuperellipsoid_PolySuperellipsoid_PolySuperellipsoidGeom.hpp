// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "PolySuperellipsoid.hpp"
#include "PolySuperellipsoidGeom.hpp"
#include "sudodem/CommonNormalSolver.hpp"
#include "sudodem/ConvexBody.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

/// Two poly-superellipsoids: the SDK's common-normal search (sudodem/CommonNormalSolver.hpp:
/// Newton on the support functions, warm-started from the previous normal, GJK/EPA as the
/// safety net), as for two superellipsoids.
class Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom final
    : public Ig2For<PolySuperellipsoid, PolySuperellipsoid, PolySuperellipsoidGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom";
  static constexpr const char* kTypeDoc =
      "Common-normal contact of two poly-superellipsoids (Newton on the support functions, warm-started, with a "
      "certified GJK/EPA fallback).";
  static void declare(Declaration<Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom>& d) {
    declareSolverParams(d);
  }
  bool go(const Scene& scene, const PolySuperellipsoid& s1, const PolySuperellipsoid& s2, Contact& c,
          PolySuperellipsoidGeom* geom) const override;

  /// A poly-superellipsoid placed for the search: box-like (GJK/EPA decides) when both
  /// exponents are below 0.5, smooth when none is (as for superellipsoids: the octants
  /// meet with a common tangent plane, so only the exponents make edges).
  static ConvexBody body(const PolySuperellipsoid& s, const Vector3r& x, const Quaternionr& q);
  /// The search between A and B (the bodies of contact c, in its order) and the geometry it
  /// gives, shared by this plugin's particle functors: false when they do not touch. `geom`:
  /// the contact's geometry, or null for a new contact (then tried first with the cheap
  /// separation certificates; hintBoundTried: the caller has tried the stored direction).
  static bool touch(const CommonNormalSolver& solver, const Scene& scene, const ConvexBody& A, const ConvexBody& B,
                    Contact& c, PolySuperellipsoidGeom* geom, bool hintBoundTried);

  CommonNormalSolver solver;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "PolySuperellipsoidGeom.hpp"
#include "sudodem/CommonNormalSolver.hpp"
#include "sudodem/ConvexShape.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

/// A poly-superellipsoid against a convex shape of another plugin (a superellipsoid, ...),
/// read through the SDK's ConvexShape, with the common-normal search. Dispatched on
/// (ConvexShape, ConvexShape), the farthest fit of any convex pair: every family's own
/// functors (two superellipsoids, a GJK particle and any convex shape, ...) are nearer and
/// keep their pairs, so this one serves only the pairs nobody else does. Shapes it does not
/// know (neither a poly-superellipsoid nor a sphere) are searched as box-like (GJK/EPA
/// decides, Newton refines EPA's normal to the common normal): the safe choice for a shape
/// whose faces and edges it cannot see.
class Ig2_ConvexShape_ConvexShape_PolySuperellipsoidGeom final
    : public Ig2For<ConvexShape, ConvexShape, PolySuperellipsoidGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_ConvexShape_ConvexShape_PolySuperellipsoidGeom";
  static constexpr const char* kTypeDoc =
      "Contact of a poly-superellipsoid and a convex shape of another family (a superellipsoid, say) by the "
      "common-normal search on their support mappings; serves the convex pairs no nearer functor takes.";
  static void declare(Declaration<Ig2_ConvexShape_ConvexShape_PolySuperellipsoidGeom>& d) { declareSolverParams(d); }
  bool go(const Scene& scene, const ConvexShape& s1, const ConvexShape& s2, Contact& c,
          PolySuperellipsoidGeom* geom) const override;

  CommonNormalSolver solver;
};

}  // namespace sudodem

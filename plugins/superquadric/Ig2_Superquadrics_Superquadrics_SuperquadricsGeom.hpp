// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "SuperquadricBody.hpp"
#include "Superquadrics.hpp"
#include "SuperquadricsGeom.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

/// Two superquadrics: common-normal search on the support functions (CommonNormalSolver),
/// warm-started from the previous normal.
class Ig2_Superquadrics_Superquadrics_SuperquadricsGeom final
    : public Ig2For<Superquadrics, Superquadrics, SuperquadricsGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_Superquadrics_Superquadrics_SuperquadricsGeom";
  static constexpr const char* kTypeDoc =
      "Common-normal contact of two superquadrics (Newton on the support functions, warm-started, with a "
      "certified fallback).";
  static void declare(Declaration<Ig2_Superquadrics_Superquadrics_SuperquadricsGeom>& d) {
    declareSolverParams(d);
    d.real(
         "blockyTolerance",
         [](Ig2_Superquadrics_Superquadrics_SuperquadricsGeom& t) -> Real& {
           return t.solver.blockyTolerances.relative;
         },
         kBlockyTolerance,
         "GJK/EPA's tolerance for pairs with a box-like body, relative to the larger bounding radius: EPA stops "
         "when the overlap along its best direction exceeds its proven lower bound by less than this")
        .range(1e-12, 1e-4);
  }
  static constexpr Real kBlockyTolerance = 1e-7;
  Ig2_Superquadrics_Superquadrics_SuperquadricsGeom() {
    solver.blockyTolerances.relative = kBlockyTolerance;
    // The depth is then within the tolerance of EPA's bound whatever the nearest face's normal.
    solver.blockyTolerances.leastOverlap = true;
  }
  bool go(const Scene& scene, const Superquadrics& s1, const Superquadrics& s2, Contact& c,
          SuperquadricsGeom* geom) const override;

  CommonNormalSolver solver;
};

}  // namespace sudodem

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
  static void declare(Declaration<Ig2_Superquadrics_Superquadrics_SuperquadricsGeom>& d) { declareSolverParams(d); }
  bool go(const Scene& scene, const Superquadrics& s1, const Superquadrics& s2, Contact& c,
          SuperquadricsGeom* geom) const override;

  CommonNormalSolver solver;
};

}  // namespace sudodem

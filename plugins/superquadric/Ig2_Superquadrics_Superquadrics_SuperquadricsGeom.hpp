// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>

#include "SuperquadricsGeom.hpp"

#include "CommonNormalSolver.hpp"
#include "sudodem/Functors.hpp"

namespace sudodem {

/// Two superquadrics: common-normal search on the support functions (CommonNormalSolver),
/// warm-started from the previous normal.
class Ig2_Superquadrics_Superquadrics_SuperquadricsGeom : public GeomFunctor {
 public:
  explicit Ig2_Superquadrics_Superquadrics_SuperquadricsGeom(const Params& p);
  static Schema schema();
  bool go(const Scene& scene, Contact& c) const override;
  std::unique_ptr<IGeom> newGeom() const override { return std::make_unique<SuperquadricsGeom>(); }

  /// Shared by the functors of this plugin: the search parameters from a schema.
  static void addSolverParams(Schema& s);
  static CommonNormalSolver solverFrom(const Params& p);

  CommonNormalSolver solver;
};

}  // namespace sudodem

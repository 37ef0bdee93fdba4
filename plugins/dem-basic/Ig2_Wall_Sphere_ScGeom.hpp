// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>

#include "ScGeom.hpp"

#include "sudodem/Functors.hpp"

namespace sudodem {

/// Wall (body 1) against sphere (body 2).
class Ig2_Wall_Sphere_ScGeom : public GeomFunctor {
 public:
  explicit Ig2_Wall_Sphere_ScGeom(const Params& p);
  static Schema schema();
  bool go(const Scene& scene, Contact& c) const override;
  std::unique_ptr<IGeom> newGeom() const override { return std::make_unique<ScGeom>(); }

  bool noRatch;
};

}  // namespace sudodem

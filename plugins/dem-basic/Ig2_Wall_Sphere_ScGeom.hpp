// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "Sphere.hpp"
#include "Wall.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/ScGeom.hpp"

namespace sudodem {

class Ig2_Wall_Sphere_ScGeom final : public Ig2For<Wall, Sphere, ScGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_Wall_Sphere_ScGeom";
  static constexpr const char* kTypeDoc = "Contact geometry of a wall and a sphere (sense 0: both sides).";
  static void declare(Declaration<Ig2_Wall_Sphere_ScGeom>& d);
  bool go(const Scene& scene, const Wall& wall, const Sphere& sphere, Contact& c, ScGeom* geom) const override;

  bool avoidGranularRatcheting = true;
};

}  // namespace sudodem

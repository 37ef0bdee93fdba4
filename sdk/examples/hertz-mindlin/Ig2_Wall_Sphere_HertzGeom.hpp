// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>

#include "HertzGeom.hpp"

#include "sudodem/Functors.hpp"

namespace hertzmindlin {

/// Contact geometry of a wall (body 1) and a sphere (body 2) for the Hertz-Mindlin law.
/// The wall is read through the SDK's PlaneShape (its axis and sense), the sphere's radius
/// through Shape::boundingRadius(). A one-sided wall (sense +1 or -1) pushes towards its
/// active side only; a two-sided wall (sense 0) towards the side the sphere's centre is on.
class Ig2_Wall_Sphere_HertzGeom : public sudodem::GeomFunctor {
 public:
  explicit Ig2_Wall_Sphere_HertzGeom(const sudodem::Params& p) : GeomFunctor(p) {}
  static sudodem::Schema schema() { return Component::baseSchema(); }
  bool go(const sudodem::Scene& scene, sudodem::Contact& c) const override;
  std::unique_ptr<sudodem::IGeom> newGeom() const override { return std::make_unique<HertzGeom>(); }
};

}  // namespace hertzmindlin

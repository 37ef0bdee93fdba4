// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>

#include "HertzGeom.hpp"

#include "sudodem/Functors.hpp"

namespace hertzmindlin {

/// Contact geometry of two spheres for the Hertz-Mindlin law. The spheres are the Sphere
/// shapes of another plugin (dem-basic): their radius is read through the SDK's
/// Shape::boundingRadius(), which is a sphere's radius.
class Ig2_Sphere_Sphere_HertzGeom : public sudodem::GeomFunctor {
 public:
  explicit Ig2_Sphere_Sphere_HertzGeom(const sudodem::Params& p) : GeomFunctor(p) {}
  static sudodem::Schema schema() { return Component::baseSchema(); }
  bool go(const sudodem::Scene& scene, sudodem::Contact& c) const override;
  std::unique_ptr<sudodem::IGeom> newGeom() const override { return std::make_unique<HertzGeom>(); }
};

}  // namespace hertzmindlin

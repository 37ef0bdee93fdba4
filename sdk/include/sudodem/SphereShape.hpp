// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <numbers>

#include "sudodem/ConvexShape.hpp"

namespace sudodem {

/// A ball of given radius about its body's position. Shapes of this kind (the Sphere of
/// dem-basic) are read through this interface by contact functors of other plugins.
class SphereShape : public ConvexShape {
 public:
  static constexpr const char* kTypeName = "SphereShape";
  using Super = ConvexShape;

  Real radius = 0;

  Real volume() const override { return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius; }
  MassProperties massProperties(Real density) const override {
    MassProperties mp;
    mp.mass = density * volume();
    mp.inertia = Vector3r::Constant(0.4 * mp.mass * radius * radius);
    return mp;
  }
  Real boundingRadius() const override { return radius; }
  /// A ball moving in the plane of a 2D scene (YADE's way of running 2D).
  bool fitsDimension(int /*dimension*/) const override { return true; }
  bool aspherical() const override { return false; }
  Real inscribedRadius() const override { return radius; }
  Vector3r supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const override {
    h = radius;
    if (J != nullptr) *J = radius * (Matrix3r::Identity() - n * n.transpose());
    return radius * n;
  }
  Real supportValue(const Vector3r& /*n*/) const override { return radius; }
  Real supportBound(const Vector3r& /*n*/) const override { return radius; }
  Real insideFunction(const Vector3r& x) const override { return x.squaredNorm() / (radius * radius); }
};

}  // namespace sudodem

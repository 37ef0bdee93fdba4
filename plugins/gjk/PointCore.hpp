// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/ConvexShape.hpp"

namespace sudodem {

/// A single point at the body's position: the core of a sphere seen as a rounded body (the
/// radius is its margin), so that the GJK/EPA routine treats a sphere exactly. Used inside
/// the contact functors only; not a registered shape.
class PointCore final : public ConvexShape {
 public:
  Vector3r supportPoint(const Vector3r& /*n*/, Real& h, Matrix3r* J) const override {
    h = 0;
    if (J != nullptr) J->setZero();
    return Vector3r::Zero();
  }
  Vector3r supportPointFrom(const Vector3r& /*d*/, int& /*hint*/) const override { return Vector3r::Zero(); }
  Real supportValue(const Vector3r& /*n*/) const override { return 0; }
  Real supportBound(const Vector3r& /*n*/) const override { return 0; }
  Real inscribedRadius() const override { return 0; }
  Real insideFunction(const Vector3r& x) const override { return x.isZero() ? 1 : 2; }
  Real volume() const override { return 0; }
  MassProperties massProperties(Real /*density*/) const override { return {}; }
  Real boundingRadius() const override { return 0; }
};

}  // namespace sudodem

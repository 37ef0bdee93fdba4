// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "GJKParticle.hpp"

namespace sudodem {

/// A sphere core of given radius, rounded by the margin (SudoDEM's GJK shape type 0).
class GJKSphere final : public GJKParticle {
 public:
  static constexpr const char* kTypeName = "GJKSphere";
  static constexpr const char* kTypeDoc =
      "GJK sphere: a ball core of radius `radius` rounded by `margin`; mass and inertia of the core "
      "(2/5 m r^2).";
  using Super = GJKParticle;
  GJKSphere() { ballCore_ = true; }
  static void declare(Declaration<GJKSphere>& d);
  void configure() override;

  Real radius = 0;

  Real volume() const override;
  MassProperties massProperties(Real density) const override;
  Real coreBoundingRadius() const override { return radius; }

  /// r n/|n| ((r, 0, 0) for n = 0); J = (r/|n|) (I - u u^T).
  Vector3r supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const override;
  Vector3r supportPointFrom(const Vector3r& d, int& hint) const override;
  Real supportValue(const Vector3r& n) const override { return radius * n.norm(); }
  Real supportBound(const Vector3r& n) const override { return radius * n.norm(); }
  Real inscribedRadius() const override { return radius; }
  /// |x|^2 / r^2.
  Real insideFunction(const Vector3r& x) const override { return x.squaredNorm() / (radius * radius); }
};

}  // namespace sudodem

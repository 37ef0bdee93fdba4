// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "GJKParticle.hpp"

namespace sudodem {

/// A right circular cone core, axis along local z, origin at its centroid: the apex at
/// z = 3h/4, the base disc of radius r at z = -h/4. The body's `pos` is therefore the
/// centroid, and the inertia is about it (SudoDEM puts the origin at mid-height and
/// takes the inertia about that point; docs/design.md §9).
class GJKCone final : public GJKParticle {
 public:
  static constexpr const char* kTypeName = "GJKCone";
  static constexpr const char* kTypeDoc =
      "GJK cone: base radius `radius`, height `height` along local z, rounded by `margin`; the body's "
      "position is the centroid (apex 3h/4 above it, base h/4 below), inertia about the centroid.";
  using Super = GJKParticle;
  GJKCone() { cheapSupportValue_ = true; }
  static void declare(Declaration<GJKCone>& d);
  void configure() override;

  Real radius = 0, height = 0;

  Real volume() const override;
  /// About the centroid: I_z = 3/10 m r^2, I_x = I_y = 3/20 m r^2 + 3/80 m h^2.
  MassProperties massProperties(Real density) const override;
  /// max(3h/4, sqrt(r^2 + h^2/16)): the apex or the base rim.
  Real coreBoundingRadius() const override;

  /// The apex if h n_z > r rho (rho = |(n_x, n_y)|; n is then within the cone's half angle
  /// of the axis), else the base rim point towards (n_x, n_y), or the base centre when rho = 0.
  /// J: zero at the apex and the base centre, (r/rho) (P - w w^T) on the rim (P the xy
  /// projector, w the unit xy direction).
  Vector3r supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const override;
  Vector3r supportPointFrom(const Vector3r& d, int& hint) const override;
  Real supportValue(const Vector3r& n) const override;
  Real supportBound(const Vector3r& n) const override { return supportValue(n); }
  /// The largest ball about the centroid inside the cone: min(h/4, distance to the slant).
  Real inscribedRadius() const override;
  /// The larger of the base gauge -z / (h/4) and the lateral gauge (h rho + r z) / (3rh/4):
  /// each is 1 on its part of the surface and 0 at the centroid, so < 1 inside, 1 on the surface.
  Real insideFunction(const Vector3r& x) const override;
  /// The base disc (as an inscribed octagon), the slant line from the apex to the rim or the
  /// support point facing n.
  void contactFeature(const Vector3r& n, Feature& out) const override;

 private:
  Vector3r support(const Vector3r& d) const;
};

}  // namespace sudodem

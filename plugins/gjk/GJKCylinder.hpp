// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "GJKParticle.hpp"

namespace sudodem {

/// A right circular cylinder core, axis along local z, centred on the body's position:
/// radius r, full height h (faces at z = +-h/2).
class GJKCylinder final : public GJKParticle {
 public:
  static constexpr const char* kTypeName = "GJKCylinder";
  static constexpr const char* kTypeDoc =
      "GJK cylinder: radius `radius`, full height `height` along local z, centred on the body, rounded by "
      "`margin`.";
  using Super = GJKParticle;
  GJKCylinder() { cheapSupportValue_ = true; }
  static void declare(Declaration<GJKCylinder>& d);
  void configure() override;

  Real radius = 0, height = 0;

  Real volume() const override;
  /// I_z = m r^2 / 2, I_x = I_y = m (3 r^2 + h^2) / 12.
  MassProperties massProperties(Real density) const override;
  Real coreBoundingRadius() const override;

  /// (r n_x/rho, r n_y/rho, +-h/2 by the sign of n_z, +h/2 for n_z = 0); rho = 0 gives the
  /// face centre. J: (r/rho) (P - w w^T) in the xy block (zero for rho = 0).
  Vector3r supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const override;
  Vector3r supportPointFrom(const Vector3r& d, int& hint) const override;
  Real supportValue(const Vector3r& n) const override;
  Real supportBound(const Vector3r& n) const override { return supportValue(n); }
  Real inscribedRadius() const override;
  /// max(rho / r, |z| / (h/2)).
  Real insideFunction(const Vector3r& x) const override;
  /// The end disc (as an inscribed octagon), the straight line of the side or the support
  /// point facing n.
  void contactFeature(const Vector3r& n, Feature& out) const override;

 private:
  Vector3r support(const Vector3r& d) const;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "GJKParticle.hpp"

namespace sudodem {

/// A rectangular box core with half-sizes `extent`, centred on the body's position.
class GJKCuboid final : public GJKParticle {
 public:
  static constexpr const char* kTypeName = "GJKCuboid";
  static constexpr const char* kTypeDoc =
      "GJK cuboid: a box core with half-sizes `extent` (local x, y, z), centred on the body, rounded by "
      "`margin`.";
  using Super = GJKParticle;
  GJKCuboid() { cheapSupportValue_ = true; }
  static void declare(Declaration<GJKCuboid>& d);
  void configure() override;

  Vector3r extent = Vector3r::Zero();

  Real volume() const override;
  /// I_x = m (e_y^2 + e_z^2) / 3 etc. (e the half-sizes).
  MassProperties massProperties(Real density) const override;
  /// |extent|, kept by configure() (every contact test asks for it twice).
  Real coreBoundingRadius() const override { return radius_; }

  /// Componentwise e_i sgn(n_i), with +e_i for n_i = 0 (SudoDEM takes 0 there, a point
  /// inside a face: GJK then sees a support point that is not a vertex and its simplex may
  /// stall on a face; a vertex is as good a support point and keeps the simplex proper). J = 0.
  Vector3r supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const override;
  Vector3r supportPointFrom(const Vector3r& d, int& hint) const override;
  Real supportValue(const Vector3r& n) const override;
  Real supportBound(const Vector3r& n) const override { return supportValue(n); }
  Real inscribedRadius() const override { return extent.minCoeff(); }
  /// max_i |x_i| / e_i.
  Real insideFunction(const Vector3r& x) const override;

  const std::vector<Vector3r>& coreVertices() const override { return corners_; }
  /// The face (4 corners), edge or corner facing n.
  void contactFeature(const Vector3r& n, Feature& out) const override;

 private:
  std::vector<Vector3r> corners_;
  Real radius_ = 0;
  Vector3r support(const Vector3r& d) const;
};

}  // namespace sudodem

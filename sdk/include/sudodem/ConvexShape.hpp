// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Shape.hpp"
#include "sudodem/SurfaceMesh.hpp"

namespace sudodem {

/// A bounded convex shape seen through its support mapping, in the body's frame (the
/// body's orientation turns it into the scene). Contact searches on support functions
/// (common normal, GJK) work on any shape of this kind.
class ConvexShape : public Shape {
 public:
  static constexpr const char* kTypeName = "ConvexShape";

  /// The surface point farthest along the unit direction n (body frame); h = n . p. J, if
  /// given, receives the derivative of the point with respect to n.
  virtual Vector3r supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const = 0;
  /// The support point in the direction d of any nonzero length, starting the search from
  /// `hint` and writing back where it ended: a polyhedron climbs its vertex graph from the
  /// last support vertex (a contact keeps the hint between steps); other shapes ignore it.
  /// The GJK/EPA routine (sudodem/ConvexContact.hpp) calls only this.
  virtual Vector3r supportPointFrom(const Vector3r& d, int& hint) const {
    (void)hint;
    Real h = 0;
    return supportPoint(d.normalized(), h, nullptr);
  }
  /// h(n) alone.
  virtual Real supportValue(const Vector3r& n) const {
    Real h = 0;
    supportPoint(n, h, nullptr);
    return h;
  }
  /// An upper bound of h(n), cheaper than h itself where the shape has one (separation tests).
  virtual Real supportBound(const Vector3r& n) const { return supportValue(n); }
  /// Radius of a ball about the body's position that lies inside the shape.
  virtual Real inscribedRadius() const = 0;
  /// Inside-outside function of a point in the body frame: < 1 inside, 1 on the surface.
  virtual Real insideFunction(const Vector3r& x) const = 0;
  bool aspherical() const override { return true; }
  /// The surface as triangles in the body frame, for pictures (VTK output): by default
  /// sampled from the support mapping (SurfaceMesh::fromSupport); a shape with an exact
  /// mesh (a polyhedron's faces) or a surface the support does not describe (a rounding
  /// margin, a 2D shape's thickness) overrides it. `resolution`: as in fromSupport.
  virtual SurfaceMesh surfaceMesh(int resolution) const { return SurfaceMesh::fromSupport(*this, resolution); }
};

}  // namespace sudodem

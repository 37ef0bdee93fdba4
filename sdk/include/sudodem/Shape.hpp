// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Component.hpp"
#include "sudodem/Types.hpp"

namespace sudodem {

/// Mass properties of a shape in its local (principal) frame.
struct MassProperties {
  Real mass = 0;
  Vector3r inertia = Vector3r::Zero();  ///< principal moments [kg m^2]
  /// The principal frame in the frame the shape was given in: a polyhedron given by its
  /// vertices keeps them in its principal frame, and the body's orientation becomes the
  /// scene's `ori` times this, so the body appears as the vertices were given.
  Quaternionr principalFrame = Quaternionr::Identity();
};

class Shape : public Component {
 public:
  using Component::Component;

  /// Index of the shape's type in the dispatch tables (set by the kernel).
  int shapeType = -1;

  virtual Real volume() const = 0;
  virtual MassProperties massProperties(Real density) const = 0;
  /// Aspherical bodies integrate rotation through angular momentum (exact for any inertia).
  virtual bool aspherical() const { return false; }
  /// Infinite or boundary shapes (walls) are fixed unless the scene says otherwise.
  virtual bool fixedByDefault() const { return false; }
  /// Radius of a sphere around the body's centre that holds the whole shape (infinity if unbounded).
  virtual Real boundingRadius() const = 0;
  /// Whether the shape can live in a scene of this dimension (2: bodies in the x-y plane,
  /// turning about z; 3: space). A shape is 3D-only unless it says otherwise, so that a
  /// shape plugin written for 3D is refused in a 2D scene rather than giving a wrong mass;
  /// planar shapes (superellipses, disks) say 2 only; spheres and walls fit both.
  virtual bool fitsDimension(int dimension) const { return dimension == 3; }
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "ExtrudedOutline.hpp"
#include "sudodem/Declaration.hpp"
#include "sudodem/SphereShape.hpp"

namespace sudodem {

/// A disk of a 2D scene: the SDK's SphereShape (so dem-basic's sphere functors, typed on
/// SphereShape, make its disk-disk and wall-disk contacts, and Bo1_Sphere_Aabb its box)
/// with the mass of a cylinder of length `thickness` along z.
class Disk final : public SphereShape {
 public:
  static constexpr const char* kTypeName = "Disk";
  static constexpr const char* kTypeDoc =
      "A disk of given radius in a 2D scene (the x-y plane; 2D scenes only): the sphere contacts of dem-basic, the "
      "mass of a cylinder of length thickness (m = rho pi r^2 t, polar moment m r^2 / 2).";
  using Super = SphereShape;
  static void declare(Declaration<Disk>& d) {
    d.real("radius", &Disk::radius, 0, "disk radius").required().min(0, true).units("m");
    d.real("thickness", &Disk::thickness, 1, "length of the cylinder along z used for the mass")
        .min(0, true)
        .units("m");
  }

  Real thickness = 1;

  Real volume() const override { return std::numbers::pi * radius * radius * thickness; }
  MassProperties massProperties(Real density) const override {
    MassProperties mp;
    mp.mass = density * volume();
    // The cylinder's moments: about z m r^2 / 2; about x and y (blocked in 2D)
    // m (3 r^2 + t^2) / 12.
    const Real side = mp.mass * (3 * radius * radius + thickness * thickness) / 12;
    mp.inertia = Vector3r(side, side, 0.5 * mp.mass * radius * radius);
    return mp;
  }
  bool fitsDimension(int dimension) const override { return dimension == 2; }
  /// For pictures (VTK output): the cylinder of length `thickness` along z, its ends the
  /// regular 12 k-gon inscribed in the circle (k = resolution; radial gap 1 - cos(pi / 12 k),
  /// 0.095 % at k = 6), not the sphere the SDK would sample from the sphere's support.
  SurfaceMesh surfaceMesh(int resolution) const override {
    if (resolution < 1) throw std::invalid_argument("Disk::surfaceMesh: resolution must be at least 1");
    const int m = 12 * resolution;
    std::vector<Vector3r> outline;
    outline.reserve(m);
    for (int i = 0; i < m; ++i) {
      const Real a = 2 * std::numbers::pi * i / m;
      outline.emplace_back(radius * std::cos(a), radius * std::sin(a), 0);
    }
    return extrudedOutline(outline, thickness);
  }
};

}  // namespace sudodem

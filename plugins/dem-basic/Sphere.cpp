// SPDX-License-Identifier: GPL-3.0-or-later
#include "Sphere.hpp"

#include <numbers>

namespace sudodem {

Sphere::Sphere(const Params& p) : Shape(p), radius(p.real("radius")) {}

Schema Sphere::schema() {
  Schema s = Component::baseSchema();
  s.real("radius", 0, "sphere radius").required().min(0, true).units("m");
  return s;
}

Real Sphere::volume() const { return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius; }

MassProperties Sphere::massProperties(Real density) const {
  MassProperties mp;
  mp.mass = density * volume();
  mp.inertia = Vector3r::Constant(0.4 * mp.mass * radius * radius);
  return mp;
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "GJKSphere.hpp"

#include <cmath>
#include <numbers>

namespace sudodem {

void GJKSphere::declare(Declaration<GJKSphere>& d) {
  d.real("radius", &GJKSphere::radius, 0, "radius of the core").required().min(0, true).units("m");
  declareMargin(d);
}

void GJKSphere::configure() {
  checkPositive(radius, "/radius", "radius");
  checkMargin();
}

Real GJKSphere::volume() const { return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius; }

MassProperties GJKSphere::massProperties(Real density) const {
  MassProperties mp;
  mp.mass = density * volume();
  mp.inertia = Vector3r::Constant(0.4 * mp.mass * radius * radius);
  return mp;
}

Vector3r GJKSphere::supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const {
  const Real len = n.norm();
  if (!(len > 0)) {
    h = 0;
    if (J) J->setZero();
    return {radius, 0, 0};
  }
  const Vector3r u = n / len;
  h = radius * len;
  if (J) *J = (radius / len) * (Matrix3r::Identity() - u * u.transpose());
  return radius * u;
}

Vector3r GJKSphere::supportPointFrom(const Vector3r& d, int& /*hint*/) const {
  const Real len = d.norm();
  if (!(len > 0)) return {radius, 0, 0};
  return (radius / len) * d;
}

}  // namespace sudodem

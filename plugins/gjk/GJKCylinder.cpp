// SPDX-License-Identifier: GPL-3.0-or-later
#include "GJKCylinder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sudodem {

void GJKCylinder::declare(Declaration<GJKCylinder>& d) {
  d.real("radius", &GJKCylinder::radius, 0, "radius of the core").required().min(0, true).units("m");
  d.real("height", &GJKCylinder::height, 0, "full height of the core, along local z")
      .required()
      .min(0, true)
      .units("m");
  declareMargin(d);
}

void GJKCylinder::configure() {
  checkPositive(radius, "/radius", "radius");
  checkPositive(height, "/height", "height");
  checkMargin();
}

Real GJKCylinder::volume() const { return std::numbers::pi * radius * radius * height; }

MassProperties GJKCylinder::massProperties(Real density) const {
  MassProperties mp;
  mp.mass = density * volume();
  const Real m = mp.mass, r2 = radius * radius, h2 = height * height;
  const Real ix = m * (3 * r2 + h2) / 12.0;
  mp.inertia = Vector3r(ix, ix, 0.5 * m * r2);
  return mp;
}

Real GJKCylinder::coreBoundingRadius() const { return std::hypot(radius, 0.5 * height); }

Vector3r GJKCylinder::support(const Vector3r& d) const {
  const Real rho = std::hypot(d[0], d[1]);
  const Real z = d[2] >= 0 ? 0.5 * height : -0.5 * height;
  if (rho > 0) return {radius * d[0] / rho, radius * d[1] / rho, z};
  return {0, 0, z};
}

Vector3r GJKCylinder::supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const {
  const Vector3r p = support(n);
  h = n.dot(p);
  if (J) {
    J->setZero();
    const Real rho = std::hypot(n[0], n[1]);
    if (rho > 0) {
      const Real wx = n[0] / rho, wy = n[1] / rho, k = radius / rho;
      (*J)(0, 0) = k * (1 - wx * wx);
      (*J)(1, 1) = k * (1 - wy * wy);
      (*J)(0, 1) = (*J)(1, 0) = -k * wx * wy;
    }
  }
  return p;
}

Vector3r GJKCylinder::supportPointFrom(const Vector3r& d, int& /*hint*/) const { return support(d); }

Real GJKCylinder::supportValue(const Vector3r& n) const {
  return radius * std::hypot(n[0], n[1]) + 0.5 * height * std::abs(n[2]);
}

Real GJKCylinder::inscribedRadius() const { return std::min(radius, 0.5 * height); }

Real GJKCylinder::insideFunction(const Vector3r& x) const {
  return std::max(std::hypot(x[0], x[1]) / radius, std::abs(x[2]) / (0.5 * height));
}

void GJKCylinder::contactFeature(const Vector3r& n, Feature& out) const {
  if (std::abs(n[2]) > kFeatureCos) {
    // Fixed in the body frame: the octagon turns with the body, never slides around the rim.
    const Real z = n[2] > 0 ? 0.5 * height : -0.5 * height;
    out.count = 8;
    for (int m = 0; m < 8; ++m) {
      const Real phi = std::numbers::pi / 4 * m;
      out.p[m] = Vector3r(radius * std::cos(phi), radius * std::sin(phi), z);
    }
    return;
  }
  const Vector3r s = support(n);
  out.p[0] = s;
  out.count = 1;
  if (std::abs(n[2]) < kFeatureSin && (s[0] != 0 || s[1] != 0)) {
    out.count = 2;
    out.p[0][2] = -0.5 * height;
    out.p[1] = s;
    out.p[1][2] = 0.5 * height;
  }
}

}  // namespace sudodem

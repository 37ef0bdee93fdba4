// SPDX-License-Identifier: GPL-3.0-or-later
#include "GJKCone.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sudodem {

void GJKCone::declare(Declaration<GJKCone>& d) {
  d.real("radius", &GJKCone::radius, 0, "radius of the base disc of the core").required().min(0, true).units("m");
  d.real("height", &GJKCone::height, 0, "height of the core (base to apex), along local z")
      .required()
      .min(0, true)
      .units("m");
  declareMargin(d);
}

void GJKCone::configure() {
  checkPositive(radius, "/radius", "radius");
  checkPositive(height, "/height", "height");
  checkMargin();
}

Real GJKCone::volume() const { return std::numbers::pi * radius * radius * height / 3.0; }

MassProperties GJKCone::massProperties(Real density) const {
  MassProperties mp;
  mp.mass = density * volume();
  const Real m = mp.mass, r2 = radius * radius, h2 = height * height;
  const Real ix = 3.0 / 20.0 * m * r2 + 3.0 / 80.0 * m * h2;
  mp.inertia = Vector3r(ix, ix, 0.3 * m * r2);
  return mp;
}

Real GJKCone::coreBoundingRadius() const {
  return std::max(0.75 * height, std::sqrt(radius * radius + height * height / 16.0));
}

Vector3r GJKCone::support(const Vector3r& d) const {
  const Real rho = std::hypot(d[0], d[1]);
  // d . apex = 3h/4 d_z against d . rim = -h/4 d_z + r rho: the apex wins when h d_z > r rho.
  // On the slant line (a tie) SudoDEM's strict test takes the rim; so does this.
  if (height * d[2] > radius * rho) return {0, 0, 0.75 * height};
  if (rho > 0) return {radius * d[0] / rho, radius * d[1] / rho, -0.25 * height};
  return {0, 0, -0.25 * height};
}

Vector3r GJKCone::supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const {
  const Vector3r p = support(n);
  h = n.dot(p);
  if (J) {
    J->setZero();
    const Real rho = std::hypot(n[0], n[1]);
    if (p[2] < 0 && rho > 0) {
      const Real wx = n[0] / rho, wy = n[1] / rho, k = radius / rho;
      (*J)(0, 0) = k * (1 - wx * wx);
      (*J)(1, 1) = k * (1 - wy * wy);
      (*J)(0, 1) = (*J)(1, 0) = -k * wx * wy;
    }
  }
  return p;
}

Vector3r GJKCone::supportPointFrom(const Vector3r& d, int& /*hint*/) const { return support(d); }

Real GJKCone::supportValue(const Vector3r& n) const { return n.dot(support(n)); }

Real GJKCone::inscribedRadius() const {
  // Distance from the centroid (0, 0, 0) to the slant line through (r, -h/4) and (0, 3h/4)
  // in the (rho, z) half-plane: the line h rho + r z = 3 r h / 4.
  const Real slant = 0.75 * radius * height / std::hypot(radius, height);
  return std::min(0.25 * height, slant);
}

Real GJKCone::insideFunction(const Vector3r& x) const {
  // The cone is {z >= -h/4} ∩ {h rho + r z <= 3rh/4}; both constraints written as gauges
  // that are 1 on their surface and 0 at the centroid, the larger one decides.
  const Real rho = std::hypot(x[0], x[1]);
  const Real base = -x[2] / (0.25 * height);
  const Real lateral = (height * rho + radius * x[2]) / (0.75 * radius * height);
  return std::max(base, lateral);
}

void GJKCone::contactFeature(const Vector3r& n, Feature& out) const {
  const Real zBase = -0.25 * height;
  if (-n[2] > kFeatureCos) {
    // Fixed in the body frame: the octagon turns with the body, never slides around the rim.
    out.count = 8;
    for (int m = 0; m < 8; ++m) {
      const Real phi = std::numbers::pi / 4 * m;
      out.p[m] = Vector3r(radius * std::cos(phi), radius * std::sin(phi), zBase);
    }
    return;
  }
  out.count = 1;
  out.p[0] = support(n);
  const Real rho = std::hypot(n[0], n[1]);
  if (!(rho > 0)) return;
  // The outward normal of the lateral surface above azimuth (n_x, n_y): (h w, r) / |(h, r)|.
  const Real slant = (height * rho + radius * n[2]) / std::hypot(height, radius);
  if (slant > kFeatureCos) {
    out.count = 2;
    out.p[0] = Vector3r(0, 0, 0.75 * height);
    out.p[1] = Vector3r(radius * n[0] / rho, radius * n[1] / rho, zBase);
  }
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "GJKCuboid.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

namespace sudodem {

void GJKCuboid::declare(Declaration<GJKCuboid>& d) {
  d.vector3("extent", &GJKCuboid::extent, {0, 0, 0}, "half-sizes of the core along local x, y, z (each > 0)")
      .required()
      .units("m");
  declareMargin(d);
}

void GJKCuboid::configure() {
  for (int k = 0; k < 3; ++k) {
    if (!(extent[k] > 0) || !std::isfinite(extent[k])) {
      throw ParamError("/extent/" + std::to_string(k), "each half-size must be a positive finite length");
    }
  }
  checkMargin();
  radius_ = extent.norm();
  corners_.clear();
  for (int i = 0; i < 8; ++i)
    corners_.emplace_back((i & 1) ? extent[0] : -extent[0], (i & 2) ? extent[1] : -extent[1],
                          (i & 4) ? extent[2] : -extent[2]);
}

Real GJKCuboid::volume() const { return 8 * extent[0] * extent[1] * extent[2]; }

MassProperties GJKCuboid::massProperties(Real density) const {
  MassProperties mp;
  mp.mass = density * volume();
  const Vector3r e2 = extent.cwiseProduct(extent);
  mp.inertia = mp.mass / 3.0 * Vector3r(e2[1] + e2[2], e2[0] + e2[2], e2[0] + e2[1]);
  return mp;
}

namespace {

// +e where d >= 0, else -e (e > 0), without a branch: the signs of the directions GJK asks
// for are as good as random, and the mispredicted branches of the plain selection took most
// of the support's time in the 500-cuboid bench. Same values as the selection, -0 included.
inline Real signedExtent(Real e, Real d) {
  const std::uint64_t flip = static_cast<std::uint64_t>(!(d >= 0)) << 63;
  return std::bit_cast<Real>(std::bit_cast<std::uint64_t>(e) ^ flip);
}

// The corner facing d (a free function: a call to the private member went through the PLT).
inline Vector3r corner(const Vector3r& e, const Vector3r& d) {
  return {signedExtent(e[0], d[0]), signedExtent(e[1], d[1]), signedExtent(e[2], d[2])};
}

}  // namespace

Vector3r GJKCuboid::support(const Vector3r& d) const { return corner(extent, d); }

Vector3r GJKCuboid::supportPoint(const Vector3r& n, Real& h, Matrix3r* J) const {
  const Vector3r p = corner(extent, n);
  h = n.dot(p);
  if (J) J->setZero();
  return p;
}

Vector3r GJKCuboid::supportPointFrom(const Vector3r& d, int& /*hint*/) const { return corner(extent, d); }

Real GJKCuboid::supportValue(const Vector3r& n) const { return n.cwiseAbs().dot(extent); }

Real GJKCuboid::insideFunction(const Vector3r& x) const { return x.cwiseAbs().cwiseQuotient(extent).maxCoeff(); }

void GJKCuboid::contactFeature(const Vector3r& n, Feature& out) const {
  const Vector3r c = support(n);  // the corner facing n
  int k = 0, l = 0;               // the axes of the largest and the smallest |n_i|
  n.cwiseAbs().maxCoeff(&k);
  n.cwiseAbs().minCoeff(&l);
  if (std::abs(n[k]) > kFeatureCos) {
    // The face normal to axis k: its corners in order around it.
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const Real si[4] = {1, -1, -1, 1}, sj[4] = {1, 1, -1, -1};
    out.count = 4;
    for (int m = 0; m < 4; ++m) {
      out.p[m] = c;
      out.p[m][i] = si[m] * extent[i];
      out.p[m][j] = sj[m] * extent[j];
    }
    return;
  }
  if (std::abs(n[l]) < kFeatureSin) {
    // The edge along axis l.
    out.count = 2;
    out.p[0] = out.p[1] = c;
    out.p[0][l] = -extent[l];
    out.p[1][l] = extent[l];
    return;
  }
  out.count = 1;
  out.p[0] = c;
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace sudodem {

using Real = double;
using Vector2r = Eigen::Matrix<Real, 2, 1>;
using Vector3r = Eigen::Matrix<Real, 3, 1>;
using Matrix3r = Eigen::Matrix<Real, 3, 3>;
using Quaternionr = Eigen::Quaternion<Real>;
using AngleAxisr = Eigen::AngleAxis<Real>;
using BodyId = std::int32_t;

/// Degrees of freedom as bits, spelled "xyzXYZ" in scenes (SudoDEM's convention).
enum Dof : std::uint8_t {
  DOF_X = 1,
  DOF_Y = 2,
  DOF_Z = 4,
  DOF_RX = 8,
  DOF_RY = 16,
  DOF_RZ = 32,
  DOF_NONE = 0,
  DOF_ALL = 63
};

/// SudoDEM's sign convention: sgn(0) = 0 (local damping relies on it).
inline Real sgn(Real x) { return x > 0 ? Real(1) : (x < 0 ? Real(-1) : Real(0)); }

}  // namespace sudodem

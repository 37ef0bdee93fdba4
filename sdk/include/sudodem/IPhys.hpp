// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <nlohmann/json.hpp>

#include "sudodem/StateIO.hpp"
#include "sudodem/Types.hpp"

namespace sudodem {

/// Contact physics: stiffnesses and the forces the law last computed (history lives here).
class IPhys {
 public:
  IPhys() = default;
  IPhys(const IPhys&) = default;
  IPhys& operator=(const IPhys&) = default;
  virtual ~IPhys() = default;

  Real kn = 0;
  Real ks = 0;
  Vector3r normalForce = Vector3r::Zero();
  Vector3r shearForce = Vector3r::Zero();

  /// What the law applied this step: the force on body 1 (body 2 gets the opposite) and
  /// the torque on each body. The kernel sums them per body in a fixed order, never with
  /// atomics, so results do not depend on the thread count.
  Vector3r force = Vector3r::Zero();
  Vector3r torque1 = Vector3r::Zero();
  Vector3r torque2 = Vector3r::Zero();

  /// Contact history for checkpoints (see IGeom::saveState).
  virtual void saveState(nlohmann::json& out) const {
    state::put(out, "kn", kn);
    state::put(out, "ks", ks);
    state::put(out, "normalForce", normalForce);
    state::put(out, "shearForce", shearForce);
    state::put(out, "force", force);
    state::put(out, "torque1", torque1);
    state::put(out, "torque2", torque2);
  }
  virtual void loadState(const nlohmann::json& in) {
    state::get(in, "kn", kn);
    state::get(in, "ks", ks);
    state::get(in, "normalForce", normalForce);
    state::get(in, "shearForce", shearForce);
    state::get(in, "force", force);
    state::get(in, "torque1", torque1);
    state::get(in, "torque2", torque2);
  }

  /// The tangent of the contact's friction angle, if the type has one.
  virtual bool frictionTangent(Real& /*out*/) const { return false; }
  /// SetFriction on a material: takes every friction-dependent value from `fresh`, a
  /// physics object of the same type that the Ip2 functor just built from the changed
  /// materials (so each plugin's combination rule applies). False: no friction here.
  virtual bool adoptFriction(const IPhys& /*fresh*/) { return false; }
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Hand-built scenes for the triaxial unit tests: shapes of the test's own (the plugin's
// sources are compiled in; no other plugin is loaded).

#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "sudodem/IGeom.hpp"
#include "sudodem/IPhys.hpp"
#include "sudodem/PlaneShape.hpp"
#include "sudodem/Scene.hpp"
#include "sudodem/Schema.hpp"

namespace triaxial_test {

using sudodem::BodyId;
using sudodem::Real;
using sudodem::Scene;
using sudodem::Vector3r;

class Ball : public sudodem::Shape {
 public:
  explicit Ball(Real r) : radius(r) {}
  Real radius;
  Real volume() const override { return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius; }
  sudodem::MassProperties massProperties(Real rho) const override {
    const Real m = rho * volume();
    return {m, Vector3r::Constant(0.4 * m * radius * radius)};
  }
  Real boundingRadius() const override { return radius; }
};

class Plane : public sudodem::PlaneShape {
 public:
  Plane(int a, int s) {
    axis = a;
    sense = s;
  }
};

inline BodyId addBall(Scene& s, Real r, const Vector3r& x, Real mass = 1) {
  const BodyId id = s.bodies.add(std::make_shared<Ball>(r), 0, x);
  s.bodies.mass[static_cast<std::size_t>(id)] = mass;
  return id;
}

inline BodyId addWall(Scene& s, int axis, int sense, const Vector3r& x, const std::string& label = "") {
  const BodyId id = s.bodies.add(std::make_shared<Plane>(axis, sense), 0, x);
  s.bodies.blockedDOFs[static_cast<std::size_t>(id)] = sudodem::DOF_ALL;
  s.bodies.label[static_cast<std::size_t>(id)] = label;
  return id;
}

/// A touching contact: normal from a to b, force `fn` on b along the normal, stiffness kn.
/// The kernel's convention: phys.force acts on body 1 (= a), body 2 gets -force.
inline void addContact(Scene& s, BodyId a, BodyId b, const Vector3r& normal, const Vector3r& point, Real fn,
                       Real kn = 1, const Vector3r& fs = Vector3r::Zero()) {
  s.contacts.insert(a, b);
  sudodem::Contact* found = s.contacts.find(a, b);
  if (found == nullptr) throw std::logic_error("addContact: the contact was not inserted");
  sudodem::Contact& c = *found;
  c.id1 = a;
  c.id2 = b;
  c.geom = std::make_unique<sudodem::IGeom>();
  c.geom->normal = normal;
  c.geom->contactPoint = point;
  c.geom->penetrationDepth = fn / kn;
  c.phys = std::make_unique<sudodem::IPhys>();
  c.phys->kn = kn;
  c.phys->normalForce = fn * normal;
  c.phys->shearForce = fs;
  c.phys->force = -(c.phys->normalForce + fs);
}

/// Sums the contact forces onto the bodies, as the kernel does after the interaction loop.
inline void gatherForces(Scene& s) {
  for (auto& f : s.bodies.force) f.setZero();
  for (const auto& c : s.contacts) {
    if (!c.isReal()) continue;
    s.bodies.force[static_cast<std::size_t>(c.id1)] += c.phys->force;
    s.bodies.force[static_cast<std::size_t>(c.id2)] -= c.phys->force;
  }
}

/// Parameters as the kernel passes them to applyParams: the schema's defaults, then `given`.
inline sudodem::Params paramsFor(const sudodem::Schema& schema, const nlohmann::json& given) {
  nlohmann::json v = nlohmann::json::object();
  for (const auto& p : schema.params()) {
    if (!p.defaultValue.is_null()) v[p.name] = p.defaultValue;
  }
  for (const auto& [k, x] : given.items()) v[k] = x;
  return sudodem::Params(v);
}

}  // namespace triaxial_test

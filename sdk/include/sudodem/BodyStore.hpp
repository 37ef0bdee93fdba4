// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sudodem/Shape.hpp"
#include "sudodem/Types.hpp"

namespace sudodem {

/// Body state as parallel arrays (structure of arrays): the hot loops stream through
/// positions, velocities and forces without chasing pointers.
class BodyStore {
 public:
  std::vector<Vector3r> pos, vel, angVel, angMom, force, torque, inertia;
  std::vector<Quaternionr> ori;
  std::vector<Real> mass;
  /// The shape's boundingRadius() when the body was added (a sphere's radius): the sphere
  /// contact loop reads it beside the positions instead of loading each shape object. Shapes
  /// do not change after insertion.
  std::vector<Real> radius;
  std::vector<std::uint8_t> blockedDOFs;  ///< Dof bits
  std::vector<std::uint8_t> aspherical;
  std::vector<std::shared_ptr<Shape>> shape;
  std::vector<int> shapeType;              ///< copy of shape->shapeType, for dispatch without indirection
  std::vector<int> material;               ///< index into Scene::materials
  std::vector<Vector3r> aabbMin, aabbMax;  ///< exact bounds, written by the Bo1 functors
  std::vector<std::string> label;
  std::vector<Vector3r> color;

  std::size_t size() const { return pos.size(); }
  bool isFixed(BodyId i) const { return blockedDOFs[static_cast<std::size_t>(i)] == DOF_ALL; }

  /// Appends a body at rest; returns its id.
  BodyId add(std::shared_ptr<Shape> s, int materialIndex, const Vector3r& position) {
    const auto id = static_cast<BodyId>(pos.size());
    pos.push_back(position);
    vel.push_back(Vector3r::Zero());
    angVel.push_back(Vector3r::Zero());
    angMom.push_back(Vector3r::Zero());
    force.push_back(Vector3r::Zero());
    torque.push_back(Vector3r::Zero());
    inertia.push_back(Vector3r::Zero());
    ori.push_back(Quaternionr::Identity());
    mass.push_back(0);
    radius.push_back(s->boundingRadius());
    blockedDOFs.push_back(DOF_NONE);
    aspherical.push_back(s->aspherical() ? 1 : 0);
    shapeType.push_back(s->shapeType);
    shape.push_back(std::move(s));
    material.push_back(materialIndex);
    aabbMin.push_back(Vector3r::Zero());
    aabbMax.push_back(Vector3r::Zero());
    label.emplace_back();
    color.push_back(Vector3r(0.5, 0.5, 0.5));
    return id;
  }

  /// Removes the bodies with remove[i] != 0; the others keep their order and are
  /// renumbered. Returns the new id of each old one (-1: removed). The caller also drops
  /// their contacts (ContactContainer::renumber) and bumps Scene::bodiesVersion.
  std::vector<BodyId> removeIf(const std::vector<std::uint8_t>& remove) {
    std::vector<BodyId> newId(size(), -1);
    std::size_t out = 0;
    for (std::size_t i = 0; i < size(); ++i) {
      if (i < remove.size() && remove[i] != 0) continue;
      newId[i] = static_cast<BodyId>(out);
      if (out != i) moveBody(i, out);
      ++out;
    }
    resizeAll(out);
    return newId;
  }

 private:
  template <class F>
  void forEachArray(F&& f) {
    f(pos), f(vel), f(angVel), f(angMom), f(force), f(torque), f(inertia), f(ori), f(mass), f(radius), f(blockedDOFs);
    f(aspherical), f(shape), f(shapeType), f(material), f(aabbMin), f(aabbMax), f(label), f(color);
  }
  void moveBody(std::size_t from, std::size_t to) {
    forEachArray([&](auto& v) { v[to] = std::move(v[from]); });
  }
  void resizeAll(std::size_t n) {
    forEachArray([&](auto& v) { v.resize(n); });
  }
};

}  // namespace sudodem

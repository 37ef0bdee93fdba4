// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>

#include "sudodem/Component.hpp"
#include "sudodem/Contact.hpp"
#include "sudodem/Material.hpp"
#include "sudodem/Scene.hpp"

namespace sudodem {

/// Bo1: writes the exact axis-aligned bounds of one body (the collider adds its margin).
class BoundFunctor : public Component {
 public:
  using Component::Component;
  virtual void go(Scene& scene, BodyId id) const = 0;
};

/// Ig2: contact geometry of (shape of id1, shape of id2). Creates contact.geom on first
/// touch. Returns false when the bodies do not touch (the kernel then resets the contact).
class GeomFunctor : public Component {
 public:
  using Component::Component;
  virtual bool go(const Scene& scene, Contact& contact) const = 0;
  /// An empty geometry of the type go() creates, for restoring contacts from checkpoints
  /// (the kernel then calls its loadState). Null: this functor's contacts cannot be restored.
  virtual std::unique_ptr<IGeom> newGeom() const { return nullptr; }
};

/// Ip2: builds contact.phys from the two materials (in the functor's order) once per contact.
class PhysFunctor : public Component {
 public:
  using Component::Component;
  virtual void go(const Scene& scene, const Material& m1, const Material& m2, Contact& contact) const = 0;
  /// An empty physics object of the type go() creates (see GeomFunctor::newGeom).
  virtual std::unique_ptr<IPhys> newPhys() const { return nullptr; }
};

/// Law: computes forces from geometry and physics, writing contact.phys->force, torque1, torque2.
/// Returns false when the contact should be dropped.
class LawFunctor : public Component {
 public:
  using Component::Component;
  virtual bool go(const Scene& scene, Contact& contact) const = 0;
};

}  // namespace sudodem

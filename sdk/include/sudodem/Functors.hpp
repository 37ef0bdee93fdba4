// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cassert>
#include <cstdint>
#include <memory>

#include "sudodem/Component.hpp"
#include "sudodem/Contact.hpp"
#include "sudodem/Material.hpp"
#include "sudodem/Scene.hpp"
#include "sudodem/Shape.hpp"

// The functor kinds as the kernel calls them (invoke), and the typed bases a plugin derives
// from (Bo1For, Ig2For, Ip2For, LawFor): they take the dispatch types, the geometry or
// physics type produced and the kernel's untyped call, and hand go() typed references. The
// kernel's dispatch tables guarantee the types (a body's shape is the functor's shape type
// or derives from it), so the downcasts are checked only in debug builds.

namespace sudodem {

namespace detail {
template <class To, class From>
To& checkedDowncast(From& from) {
  assert(dynamic_cast<std::remove_reference_t<To>*>(&from) != nullptr && "dispatch gave a functor the wrong type");
  return static_cast<To&>(from);
}
}  // namespace detail

/// Bo1: writes the exact axis-aligned bounds of one body (the collider adds its margin).
class BoundFunctor : public Component {
 public:
  virtual void invoke(Scene& scene, BodyId id) const = 0;
};

class LawFunctor;

/// What a fused contact step (GeomFunctor::fuse) did with one contact.
enum class FusedOutcome : std::uint8_t {
  Apart,         ///< the geometry found the bodies apart (the kernel resets the contact)
  Kept,          ///< geometry and law ran; the law keeps the contact
  Ended,         ///< geometry and law ran; the law ends the contact (the kernel resets it)
  NeedsPhysics,  ///< geometry ran and the contact has no physics yet: the kernel runs its Ip2, then its law
};
/// One contact's geometry and law in one call: the arithmetic of the Ig2's invoke() followed by
/// the law's, so the results are bit for bit those of the separate calls.
using FusedContactStep = FusedOutcome (*)(const Scene& scene, Contact& contact, const GeomFunctor& ig2,
                                          const LawFunctor& law);

/// Ig2: contact geometry of (shape of id1, shape of id2). Creates contact.geom on first
/// touch. Returns false when the bodies do not touch (the kernel then resets the contact).
class GeomFunctor : public Component {
 public:
  virtual bool invoke(const Scene& scene, Contact& contact) const = 0;
  /// An empty geometry of the type invoke() creates, for restoring contacts from checkpoints
  /// (the kernel then calls its loadState).
  virtual std::unique_ptr<IGeom> newGeom() const = 0;
  /// An internal fast path, chosen by the kernel when it builds its dispatch tables: a
  /// function that runs this functor and `law` on a contact in one call (no virtual call
  /// per functor, the two inlined into one loop body), or null. It must compute exactly
  /// what invoke() and law.invoke() compute; the functors stay the components a scene names.
  virtual FusedContactStep fuse(const LawFunctor& /*law*/) const { return nullptr; }
};

/// Ip2: builds contact.phys from the two materials (in the functor's order) once per contact.
class PhysFunctor : public Component {
 public:
  virtual void invoke(const Scene& scene, const Material& m1, const Material& m2, Contact& contact) const = 0;
  /// An empty physics object of the type invoke() creates (see GeomFunctor::newGeom).
  virtual std::unique_ptr<IPhys> newPhys() const = 0;
};

/// Law: computes forces from geometry and physics, writing contact.phys->force, torque1, torque2.
/// Returns false when the contact should be dropped.
class LawFunctor : public Component {
 public:
  virtual bool invoke(const Scene& scene, Contact& contact) const = 0;
};

/// A Bo1 functor for shape type S.
template <class S>
class Bo1For : public BoundFunctor {
 public:
  using Shape1 = S;
  void invoke(Scene& scene, BodyId id) const final {
    go(scene, id, detail::checkedDowncast<const S>(*scene.bodies.shape[static_cast<std::size_t>(id)]));
  }
  virtual void go(Scene& scene, BodyId id, const S& shape) const = 0;
};

/// An Ig2 functor for the shape pair (S1, S2) that produces geometry G. go() gets the
/// contact's geometry, or null before the first touch (create() makes it).
template <class S1, class S2, class G>
class Ig2For : public GeomFunctor {
 public:
  using Shape1 = S1;
  using Shape2 = S2;
  using Geom = G;
  bool invoke(const Scene& scene, Contact& c) const final {
    const auto& sh = scene.bodies.shape;
    return go(scene, detail::checkedDowncast<const S1>(*sh[static_cast<std::size_t>(c.id1)]),
              detail::checkedDowncast<const S2>(*sh[static_cast<std::size_t>(c.id2)]), c,
              c.geom ? &detail::checkedDowncast<G>(*c.geom) : nullptr);
  }
  std::unique_ptr<IGeom> newGeom() const final { return std::make_unique<G>(); }
  virtual bool go(const Scene& scene, const S1& s1, const S2& s2, Contact& c, G* geom) const = 0;

 protected:
  /// The geometry of a contact that starts touching now.
  static G& create(Contact& c) {
    auto g = std::make_unique<G>();
    G& ref = *g;
    c.geom = std::move(g);
    return ref;
  }
};

/// An Ip2 functor for the material pair (M1, M2) that produces physics P: go() fills a
/// fresh P, which then becomes the contact's.
template <class M1, class M2, class P>
class Ip2For : public PhysFunctor {
 public:
  using Material1 = M1;
  using Material2 = M2;
  using Phys = P;
  void invoke(const Scene& scene, const Material& m1, const Material& m2, Contact& c) const final {
    auto p = std::make_unique<P>();
    go(scene, detail::checkedDowncast<const M1>(m1), detail::checkedDowncast<const M2>(m2), c, *p);
    c.phys = std::move(p);
  }
  std::unique_ptr<IPhys> newPhys() const final { return std::make_unique<P>(); }
  virtual void go(const Scene& scene, const M1& m1, const M2& m2, const Contact& c, P& phys) const = 0;
};

/// A law for geometry G (or a type derived from it) with physics P (likewise).
template <class G, class P>
class LawFor : public LawFunctor {
 public:
  using Geom = G;
  using Phys = P;
  bool invoke(const Scene& scene, Contact& c) const final {
    return go(scene, detail::checkedDowncast<G>(*c.geom), detail::checkedDowncast<P>(*c.phys), c);
  }
  virtual bool go(const Scene& scene, G& geom, P& phys, Contact& c) const = 0;
};

}  // namespace sudodem

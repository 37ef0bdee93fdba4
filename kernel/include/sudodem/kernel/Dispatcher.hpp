// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sudodem/Functors.hpp"
#include "sudodem/Scene.hpp"
#include "sudodem/kernel/ComponentFactory.hpp"
#include "sudodem/kernel/Diagnostics.hpp"
#include "sudodem/kernel/Registry.hpp"

namespace sudodem {

/// The three pair tables (Ig2 over shapes, Ip2 over materials, Law over geometry and
/// physics) plus the Bo1 table, built and checked before step 0 and immutable afterwards.
class Dispatcher {
 public:
  struct Functors {
    std::vector<std::shared_ptr<Component>> bound, geom, phys, law;
  };

  /// Builds the tables for the shapes and materials present in `scene`. Functors listed
  /// in the scene are used; for a kind with none listed, the registered functors that
  /// cover what is present are instantiated with defaults. Every pair that can occur must
  /// be covered: a gap is recorded in `diag` (pointer `where` for each kind).
  /// Where each kind of functor list is (or would be) in the scene, for messages.
  struct Where {
    std::string bound = "/engines", geom = "/engines", phys = "/engines", law = "/engines";
  };
  /// A kind of body that is not in the scene yet but will be added while it runs (by an
  /// engine that inserts bodies, see BodySource): the tables cover it as if several such
  /// bodies were present.
  struct Planned {
    int shapeType = 0;
    int material = 0;
    bool movable = true;
  };
  /// Auto-picked functors are built by `factory`, like listed ones: their defaults are
  /// validated and evaluated by the same code, and problems go to its Diagnostics.
  void build(const Registry& registry, ComponentFactory& factory, Scene& scene, Functors listed, const Where& where,
             const std::vector<Planned>& planned = {});

  /// Fixes the body order of a new contact and caches its functors. Returns false (and
  /// caches nothing) if the tables have no functors for the pair: such pairs cannot occur
  /// after a successful build, except pairs of two fixed bodies, which colliders skip.
  bool resolve(const Scene& scene, Contact& c) const {
    const auto& b = scene.bodies;
    const int s1 = b.shapeType[static_cast<std::size_t>(c.id1)], s2 = b.shapeType[static_cast<std::size_t>(c.id2)];
    const GeomSlot& g = geom_[static_cast<std::size_t>(s1 * nShapes_ + s2)];
    if (g.functor == nullptr) return false;
    if (g.swap) std::swap(c.id1, c.id2);
    const int m1 = b.material[static_cast<std::size_t>(c.id1)], m2 = b.material[static_cast<std::size_t>(c.id2)];
    const PhysSlot& p = phys_[static_cast<std::size_t>(m1 * nMaterials_ + m2)];
    if (p.functor == nullptr) return false;
    const LawFunctor* law = law_[static_cast<std::size_t>(g.index * nPhys_ + p.index)];
    if (law == nullptr) return false;
    c.ig2 = g.functor;
    c.ip2 = p.functor;
    c.ip2Swapped = p.swap;
    c.law = law;
    return true;
  }

  /// An (Ig2, law) pair of the tables whose Ig2 offers a fused step for the law (GeomFunctor::fuse).
  struct FusedPair {
    const GeomFunctor* ig2 = nullptr;
    const LawFunctor* law = nullptr;
    FusedContactStep step = nullptr;
  };
  const std::vector<FusedPair>& fused() const { return fused_; }

  /// A human-readable account of what was picked (sudodem-run --dispatch).
  std::string describe(const Scene& scene) const;

  /// Functors that must stay alive (listed or auto-built).
  const Functors& functors() const { return functors_; }

 private:
  struct GeomSlot {
    const GeomFunctor* functor = nullptr;
    bool swap = false;
    int index = -1;  ///< into geomUsed_
  };
  struct PhysSlot {
    const PhysFunctor* functor = nullptr;
    bool swap = false;
    int index = -1;  ///< into physUsed_
  };
  struct Used {
    std::string functorName, producedType;
  };
  int nShapes_ = 0, nMaterials_ = 0, nPhys_ = 0;
  std::vector<GeomSlot> geom_;
  std::vector<PhysSlot> phys_;
  std::vector<const LawFunctor*> law_;
  std::vector<FusedPair> fused_;
  std::vector<Used> geomUsed_, physUsed_;
  std::vector<std::string> shapeNames_;
  Functors functors_;
  std::vector<std::string> report_;
};

}  // namespace sudodem

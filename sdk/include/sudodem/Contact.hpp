// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <memory>

#include "sudodem/IGeom.hpp"
#include "sudodem/IPhys.hpp"
#include "sudodem/Types.hpp"

namespace sudodem {

class GeomFunctor;
class PhysFunctor;
class LawFunctor;

/// A pair of bodies whose bounds overlap ("potential") or that touch ("real": geometry and
/// physics exist). The body order is fixed when the functors are resolved, so that body 1
/// has the first shape type of the Ig2 functor. Kept to one cache line: the interaction
/// loop streams through every contact each step, most of them potential ones; the forces
/// live in the physics object, which only real contacts have.
struct Contact {
  BodyId id1 = -1;
  BodyId id2 = -1;
  std::unique_ptr<IGeom> geom;
  std::unique_ptr<IPhys> phys;

  /// Functors resolved once per contact from the kernel's dispatch tables.
  const GeomFunctor* ig2 = nullptr;
  const PhysFunctor* ip2 = nullptr;
  const LawFunctor* law = nullptr;
  bool ip2Swapped = false;  ///< the Ip2 functor takes the materials in the other order
  /// Scratch of the geometry functor for a pair that does not touch, kept across steps (the
  /// kernel never reads or resets it): the superquadric functors keep a separating
  /// direction there, quantised, and re-check it exactly the next step, which is cheaper
  /// than a new search. It sits in padding: the record stays one cache line.
  std::int16_t narrowPhaseHint[3] = {0, 0, 0};

  long long iterMadeReal = -1;

  bool isReal() const { return geom != nullptr && phys != nullptr; }
  bool isFresh(long long iter) const { return iterMadeReal == iter; }
  /// Back to a potential contact: history is dropped.
  void reset() {
    geom.reset();
    phys.reset();
    iterMadeReal = -1;
  }
};

}  // namespace sudodem

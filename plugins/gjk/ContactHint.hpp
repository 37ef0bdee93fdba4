// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "sudodem/Contact.hpp"

namespace sudodem {

/// What a GJK contact functor keeps in Contact::narrowPhaseHint while a pair does not
/// touch (no geometry to hold a warm start): bodies move little per step, so last step's
/// separating direction usually still separates, and checking it by the support values
/// replaces a search. Quantised to 16 bits per component: any direction is a valid
/// certificate, so the rounding changes only the cost, never whether the pair touches.
/// A wall contact, whose direction is the wall's normal, keeps the particle's last support
/// vertex there instead (polyhedra climb from it).
namespace contact_hint {

inline void storeDirection(Contact& c, const Vector3r& unit) {
  for (int k = 0; k < 3; ++k) c.narrowPhaseHint[k] = static_cast<std::int16_t>(std::lround(unit[k] * 32767.0));
}
/// The stored direction, unnormalised (zero: none).
inline Vector3r direction(const Contact& c) {
  return {static_cast<Real>(c.narrowPhaseHint[0]), static_cast<Real>(c.narrowPhaseHint[1]),
          static_cast<Real>(c.narrowPhaseHint[2])};
}

/// A support vertex index (-1: none; indices beyond 16 bits are not kept).
inline void storeVertex(Contact& c, int vertex) {
  c.narrowPhaseHint[0] =
      vertex >= 0 && vertex < std::numeric_limits<std::int16_t>::max() ? static_cast<std::int16_t>(vertex + 1) : 0;
}
inline int vertex(const Contact& c) { return static_cast<int>(c.narrowPhaseHint[0]) - 1; }

}  // namespace contact_hint
}  // namespace sudodem

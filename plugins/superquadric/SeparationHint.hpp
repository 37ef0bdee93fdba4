// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cmath>
#include <cstdint>

#include "CommonNormalSolver.hpp"
#include "sudodem/Contact.hpp"

namespace sudodem {

/// A separating direction kept in Contact::narrowPhaseHint between steps. Bodies move
/// little per step, so last step's separating direction usually still separates: checking
/// it (first with the pow-free bounds, then exactly) replaces a search. Any direction is a
/// valid certificate whatever its rounding, so 16 bits per component are enough, and the
/// outcome of the contact test never depends on the hint (only its cost does).
namespace separation_hint {

inline void store(Contact& c, const Vector3r& dir) {
  for (int k = 0; k < 3; ++k) c.narrowPhaseHint[k] = static_cast<std::int16_t>(std::lround(dir[k] * 32767.0));
}
inline void clear(Contact& c) { c.narrowPhaseHint[0] = c.narrowPhaseHint[1] = c.narrowPhaseHint[2] = 0; }

/// Proves that the bodies do not touch from the stored direction or the centre line
/// (cheap tests only); stores the direction that worked. false: not proved.
inline bool provesSeparation(Contact& c, const ConvexBody& A, const ConvexBody& B) {
  const Vector3r hint(c.narrowPhaseHint[0], c.narrowPhaseHint[1], c.narrowPhaseHint[2]);
  const Real hn = hint.norm();
  if (hn > 0) {
    const Vector3r u = hint / hn;
    if (CommonNormalSolver::separatedByBound(A, B, u)) return true;
  }
  const Vector3r d = B.pos - A.pos;
  const Real dn = d.norm();
  if (dn > 0) {
    const Vector3r u = d / dn;
    if (CommonNormalSolver::separatedByBound(A, B, u)) {
      store(c, u);
      return true;
    }
  }
  if (hn > 0 && CommonNormalSolver::separatedAlong(A, B, hint / hn)) return true;
  return false;
}

}  // namespace separation_hint
}  // namespace sudodem

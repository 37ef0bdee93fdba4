// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cmath>
#include <cstdint>

#include "sudodem/CommonNormalSolver.hpp"
#include "sudodem/Contact.hpp"

namespace sudodem {

/// A separating direction kept in Contact::narrowPhaseHint between steps. Bodies move
/// little per step, so last step's separating direction usually still separates: checking
/// it (first with the cheap upper bounds of the support functions, then exactly) replaces a
/// search. Any direction is a valid certificate whatever its rounding, so 16 bits per
/// component are enough, and the outcome of the contact test never depends on the hint
/// (only its cost does).
namespace separation_hint {

inline void store(Contact& c, const Vector3r& dir) {
  for (int k = 0; k < 3; ++k) c.narrowPhaseHint[k] = static_cast<std::int16_t>(std::lround(dir[k] * 32767.0));
}
inline void clear(Contact& c) { c.narrowPhaseHint[0] = c.narrowPhaseHint[1] = c.narrowPhaseHint[2] = 0; }

/// The stored direction, unnormalised (the bound test is positively homogeneous).
inline Vector3r direction(const Contact& c) {
  return {static_cast<Real>(c.narrowPhaseHint[0]), static_cast<Real>(c.narrowPhaseHint[1]),
          static_cast<Real>(c.narrowPhaseHint[2])};
}

/// The stored direction separates shape s1 (at x1, turned by q1) and s2, by their
/// supportBound; checked before the bodies' rotation matrices are built (most pairs the
/// collider keeps do not touch, and this is their whole cost). S1, S2: ConvexShape types
/// (a final class makes the calls direct).
template <class S1, class S2>
bool provesSeparationQuick(const Contact& c, const S1& s1, const Vector3r& x1, const Quaternionr& q1, const S2& s2,
                           const Vector3r& x2, const Quaternionr& q2) {
  const Vector3r u = direction(c);
  if (u.isZero()) return false;
  return s1.supportBound(q1.conjugate() * u) + s2.supportBound(q2.conjugate() * (-u)) < u.dot(x2 - x1);
}

/// Proves that the bodies do not touch from the stored direction or the centre line
/// (cheap tests only); stores the direction that worked. false: not proved. hintBoundTried:
/// the caller has already tried the stored direction with the bounds. Body: as for
/// CommonNormalSolver::solve.
template <class Body>
bool provesSeparation(Contact& c, const Body& A, const Body& B, bool hintBoundTried = false) {
  const Vector3r hint = direction(c);
  const Real hn = hint.norm();
  if (hn > 0 && !hintBoundTried) {
    if (CommonNormalSolver::separatedByBound(A, B, hint / hn)) return true;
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

// SPDX-License-Identifier: GPL-3.0-or-later
#include "GJKSearch.hpp"

#include "ContactHint.hpp"

namespace sudodem::gjk_search {

bool touch(Contact& c, const GJKParticleGeom* geom, const convex::PlacedShape& a, const convex::PlacedShape& b,
           convex::Counters& counters, convex::Result& r, convex::WarmStart& warm, bool polytopes) {
  if (geom != nullptr) {
    warm = geom->warm;
  } else {
    // The hint's test first: most of these pairs end there, and clearing the warm start
    // (some 200 bytes) for them was a visible part of the step.
    const Vector3r hint = contact_hint::direction(c);
    const Real len = hint.norm();
    int h1 = -1, h2 = -1;
    if (len > 0 && convex::separatedAlong(a, b, hint, h1, h2)) return false;
    warm = convex::WarmStart{};
    warm.hint1 = h1;
    warm.hint2 = h2;
    if (len > 0) warm.direction = hint / len;
  }
  convex::Tolerances tol;
  tol.simplexFirst = polytopes;
  r = convex::contact(a, b, warm, tol, &counters);
  if (r.touching && r.depth > 0) return true;
  contact_hint::storeDirection(c, r.normal);
  return false;
}

}  // namespace sudodem::gjk_search

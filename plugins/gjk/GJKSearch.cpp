// SPDX-License-Identifier: GPL-3.0-or-later
#include "GJKSearch.hpp"

#include "ContactHint.hpp"

namespace sudodem::gjk_search {

bool touchInPlace(Contact& c, convex::WarmStart* kept, const convex::PlacedShape& a, const convex::PlacedShape& b,
                  convex::Counters& counters, convex::Result& r, std::optional<convex::WarmStart>& fresh,
                  bool polytopes) {
  convex::WarmStart* warm = kept;
  if (warm == nullptr) {
    // The hint's test first: most of these pairs end there, and clearing a warm start for
    // them was a visible part of the step.
    const Vector3r hint = contact_hint::direction(c);
    const Real len = hint.norm();
    int h1 = -1, h2 = -1;
    if (len > 0 && convex::separatedAlong(a, b, hint, h1, h2)) return false;
    warm = &fresh.emplace();
    warm->hint1 = h1;
    warm->hint2 = h2;
    if (len > 0) warm->direction = hint / len;
  }
  convex::Tolerances tol;
  tol.simplexFirst = polytopes;
  r = convex::contact(a, b, *warm, tol, &counters);
  if (r.touching && r.depth > 0) return true;
  contact_hint::storeDirection(c, r.normal);
  return false;
}

bool touch(Contact& c, const GJKParticleGeom* geom, const convex::PlacedShape& a, const convex::PlacedShape& b,
           convex::Counters& counters, convex::Result& r, convex::WarmStart& warm, bool polytopes) {
  std::optional<convex::WarmStart> fresh;
  if (geom != nullptr) {
    warm = geom->warm;
    return touchInPlace(c, &warm, a, b, counters, r, fresh, polytopes);
  }
  const bool touching = touchInPlace(c, nullptr, a, b, counters, r, fresh, polytopes);
  if (fresh) warm = *fresh;
  return touching;
}

}  // namespace sudodem::gjk_search

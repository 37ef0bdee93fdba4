// SPDX-License-Identifier: GPL-3.0-or-later
#include "GJKSearch.hpp"

#include <cmath>

#include "ContactHint.hpp"

namespace sudodem::gjk_search {

bool touchInPlace(Contact& c, convex::WarmStart* kept, const convex::PlacedShape& a, const convex::PlacedShape& b,
                  convex::Counters& counters, convex::Result& r, std::optional<convex::WarmStart>& fresh,
                  bool polytopes, bool hintTested) {
  convex::WarmStart* warm = kept;
  if (warm == nullptr) {
    // The hint's test first: most of these pairs end there, and clearing a warm start for
    // them was a visible part of the step.
    const Vector3r hint = contact_hint::direction(c);
    const Real len = hint.norm();
    int h1 = -1, h2 = -1;
    if (!hintTested && len > 0 && convex::separatedAlong(a, b, hint, h1, h2)) return false;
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

bool touchKept(Contact& c, convex::WarmStart& kept, const convex::PlacedShape& a, const convex::PlacedShape& b,
               convex::Counters& counters, convex::Result& r, bool polytopes) {
  convex::Tolerances tol;
  tol.simplexFirst = polytopes;
  r = convex::contact(a, b, kept, tol, &counters);
  if (r.touching && r.depth > 0) return true;
  contact_hint::storeDirection(c, r.normal);
  return false;
}

bool hintSeparates(const Contact& c, const ConvexShape& s1, const Quaternionr& q1, const ConvexShape& s2,
                   const Quaternionr& q2, const Vector3r& d, Real marginSum) {
  const Vector3r hint = contact_hint::direction(c);
  const Real len2 = hint.squaredNorm();
  if (!(len2 > 0)) return false;
  // Body 1 reaches hint . x1 + h1(hint) along the hint, body 2 starts at hint . x2 - h2(-hint).
  const Real reach1 = s1.supportValue(q1.conjugate() * hint);
  const Real reach2 = s2.supportValue(q2.conjugate() * Vector3r(-hint));
  return hint.dot(d) - reach1 - reach2 > marginSum * std::sqrt(len2);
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

// SPDX-License-Identifier: GPL-3.0-or-later
#include "GJKSearch.hpp"

#include "ContactHint.hpp"

namespace sudodem::gjk_search {

bool touch(Contact& c, const GJKParticleGeom* geom, const convex::PlacedShape& a, const convex::PlacedShape& b,
           convex::Counters& counters, convex::Result& r, convex::WarmStart& warm) {
  if (geom != nullptr) {
    warm = geom->warm;
  } else {
    warm = convex::WarmStart{};
    const Vector3r hint = contact_hint::direction(c);
    const Real len = hint.norm();
    if (len > 0) {
      if (convex::separatedAlong(a, b, hint, warm.hint1, warm.hint2)) return false;
      warm.direction = hint / len;
    }
  }
  r = convex::contact(a, b, warm, convex::Tolerances{}, &counters);
  if (r.touching && r.depth > 0) return true;
  contact_hint::storeDirection(c, r.normal);
  return false;
}

}  // namespace sudodem::gjk_search

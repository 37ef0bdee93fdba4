// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>

#include "GJKParticleGeom.hpp"
#include "sudodem/Contact.hpp"
#include "sudodem/ConvexContact.hpp"

namespace sudodem::gjk_search {

/// The GJK/EPA contact of two placed rounded cores for a contact functor: warm-started from
/// the running geometry's WarmStart, or, for a pair that does not touch yet, from the
/// direction kept in Contact::narrowPhaseHint (which, if it still separates the bodies by
/// their support values, ends the test without a search). A pair found apart keeps its
/// separating direction in the hint. True: the rounded bodies overlap (r.depth > 0), and
/// `warm` is what the geometry keeps for the next step. `polytopes`: both cores are polytopes
/// (the search then starts from the warm simplex's closest point, convex::Tolerances::simplexFirst).
bool touch(Contact& c, const GJKParticleGeom* geom, const convex::PlacedShape& a, const convex::PlacedShape& b,
           convex::Counters& counters, convex::Result& r, convex::WarmStart& warm, bool polytopes = false);

/// The same search in place: `kept` is the running geometry's warm start, updated by the
/// search (a geometry whose bodies are found apart is reset by the interaction loop, so its
/// warm start may change), or null for a pair without geometry, whose warm start is then
/// made in `fresh` (set whenever the search ran). Saves the two copies of the warm start
/// (some 200 bytes each) that `touch` makes for every contact. `hintTested`: the caller
/// has tried the hint's direction already (hintSeparates), which is then not tried again.
bool touchInPlace(Contact& c, convex::WarmStart* kept, const convex::PlacedShape& a, const convex::PlacedShape& b,
                  convex::Counters& counters, convex::Result& r, std::optional<convex::WarmStart>& fresh,
                  bool polytopes, bool hintTested = false);

/// touchInPlace for a running geometry (its warm start `kept`), without the fresh one.
bool touchKept(Contact& c, convex::WarmStart& kept, const convex::PlacedShape& a, const convex::PlacedShape& b,
               convex::Counters& counters, convex::Result& r, bool polytopes);

/// The hint's test from the support values of two cores whose supportValue is exact (the
/// rounded bodies, margins m1 + m2, are apart along the hint direction), with the
/// orientations as quaternions: for a pair without geometry, before the rotation matrices
/// of a search are made. False when there is no hint or it does not separate them.
bool hintSeparates(const Contact& c, const ConvexShape& s1, const Quaternionr& q1, const ConvexShape& s2,
                   const Quaternionr& q2, const Vector3r& d, Real marginSum);

}  // namespace sudodem::gjk_search

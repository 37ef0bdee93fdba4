// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <atomic>

#include "sudodem/ConvexContact.hpp"
#include "sudodem/Declaration.hpp"

namespace sudodem {

/// The GJK/EPA counters of a contact functor T (a member `counters`) as read-only
/// attributes, which recorders read as "<label>.epa" and `sudodem-run --timing` prints.
template <class T>
void declareCounterAttributes(Declaration<T>& d) {
  const auto read = [](const std::atomic<std::int64_t>& a) {
    return static_cast<double>(a.load(std::memory_order_relaxed));
  };
  d.attribute(
      "epa", [read](const T& t) { return read(t.counters.epa); },
      "searches in which the cores overlapped, so that EPA measured the penetration");
  d.attribute(
      "gjkIterationLimit", [read](const T& t) { return read(t.counters.gjkIterationLimit); },
      "GJK searches stopped at the iteration limit (the best bound was used)");
  d.attribute(
      "epaFallback", [read](const T& t) { return read(t.counters.epaFallback); },
      "EPA searches that could not build or expand the polytope (degenerate) and used the fallback answer");
  d.attribute(
      "epaIterationLimit", [read](const T& t) { return read(t.counters.epaIterationLimit); },
      "EPA searches stopped at the iteration limit (round cores), answered by the least support overlap seen");
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sudodem/Engine.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/kernel/ContactGather.hpp"

namespace sudodem {

class Dispatcher;

/// Narrow phase, contact physics and laws for every contact, then the per-body force
/// gather in contact order (deterministic for any thread count).
class InteractionLoop : public Engine {
 public:
  static constexpr const char* kTypeName = "InteractionLoop";
  static constexpr const char* kTypeDoc =
      "Runs, for every contact, its geometry (Ig2), physics (Ip2) and law functors from the dispatch tables, then "
      "sums the contact forces on each body.";
  static void declare(Declaration<InteractionLoop>& d);
  void setDispatcher(const Dispatcher* d) { dispatcher_ = d; }
  void run(Scene& scene) override;

  /// The functors listed in the scene (the dispatcher builds its tables from them).
  std::vector<std::shared_ptr<GeomFunctor>> geometry;
  std::vector<std::shared_ptr<PhysFunctor>> physics;
  std::vector<std::shared_ptr<LawFunctor>> laws;

  /// Per-functor figures of sudodem-run --timing: every call is counted, and the calls of
  /// one contact in kSampleEvery (pseudo-randomly spread) are timed (the total time is estimated from them).
  struct FunctorTiming {
    const Component* functor = nullptr;
    char kind = 0;  ///< 'G' geometry (Ig2), 'P' physics (Ip2), 'L' law
    long long calls = 0;
    long long sampledCalls = 0;
    double sampledTicks = 0;  ///< time-stamp counter ticks of the sampled calls
  };
  static constexpr int kSampleShift = 6;
  static constexpr long long kSampleEvery = 1LL << kSampleShift;
  /// Set by Simulation when it times the engines.
  bool timing = false;
  const std::vector<FunctorTiming>& functorTiming() const { return timing_; }
  /// The estimated time of all the calls of a row: the sampled calls' (less the cost of
  /// reading the counter) scaled by calls / sampled calls.
  double functorSeconds(const FunctorTiming& r) const;

 private:
  void mergeTally(const std::vector<FunctorTiming>& rows);
  void calibrateTicks(bool end);
  std::vector<FunctorTiming> timing_;
  double clock0_ = 0, clockSpan_ = 0, tickSpan_ = 0, tickOverhead_ = 0;
  std::uint64_t tick0_ = 0;
  const Dispatcher* dispatcher_ = nullptr;
  std::size_t real_ = 0, potential_ = 0;
  ContactGather gather_;
  std::vector<double> chunkSeconds_;  ///< the last parallel loop's time per chunk (ContactGather::balance)
  /// Whether the loop prefetches the contacts ahead (their geometry and physics lie
  /// scattered on the heap), and the step it was last decided at.
  bool prefetch_ = false;
  long long prefetchCheckedAt_ = -1;
};

}  // namespace sudodem

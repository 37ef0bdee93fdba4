// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "CellGrid.hpp"
#include "sudodem/Engine.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/Params.hpp"
#include "sudodem/Scene.hpp"
#include "sudodem/Schema.hpp"
#include "sudodem/Types.hpp"

namespace sudodem {

/// Sweep-and-prune broad phase with a fixed Verlet margin (SudoDEM's InsertionSortCollider).
///
/// Each run computes the exact bounds of every body with its Bo1 functor, enlarges them by
/// the Verlet distance and finds every pair of overlapping enlarged boxes, either by
/// sweeping a persistent array of the lower bounds along `sortAxis` (re-sorted by insertion
/// sort) or through a cell grid (CellGrid), whichever the last runs measured faster. Both
/// find the same pairs; they are put in (id1, id2) order and merged with the contact list
/// in one pass (ContactContainer::mergePairs), so the choice never changes a result.
/// Between runs the collider only checks, in O(N), whether some body moved (or, if it is
/// aspherical, turned) far enough to leave its enlarged box; until then every pair that can
/// touch is already in the contact container.
class InsertionSortCollider final : public Engine {
 public:
  static constexpr const char* kTypeName = "InsertionSortCollider";
  static constexpr const char* kTypeDoc =
      "Sweep-and-prune broad phase: computes every body's bounds with its Bo1 functor, enlarges them by a Verlet "
      "margin and adds a potential contact for every pair of overlapping boxes (except two fixed bodies); runs only "
      "when some body may have left its enlarged box";
  static void declare(Declaration<InsertionSortCollider>& d);
  void configure() override;

  void setup(Scene& scene) override;
  void run(Scene& scene) override;
  void finish(Scene& scene) override;
  /// The Verlet references (positions and orientations at the last bound update) and the
  /// run count: with them a resumed run triggers the broad phase at the same steps. The
  /// sorted array needs no saving: its order is total, so a re-sort gives the same array.
  void saveState(nlohmann::json& out) const override;
  void loadState(const nlohmann::json& in) override;

  /// Whether the broad phase has to run at this step (first run, bodies added or removed,
  /// or some body may have left its enlarged box). O(N), no allocation.
  bool needsRun(const Scene& scene) const;

  /// The Verlet distance in use (|verletDist| x smallest bounding radius when negative).
  Real effectiveVerletDist() const { return verletDist_; }
  /// How many times the broad phase ran.
  long long numRuns() const { return numRuns_; }
  /// How many of those runs found the pairs through the cell grid.
  long long gridRuns() const { return gridRuns_; }

  /// How the pairs are found: the sweep along sortAxis, the cell grid, or whichever of the
  /// two the runs so far measured faster (the grid where it applies).
  enum class Method { Auto, Sweep, Grid };

  /// The Bo1 functors listed in the scene (the dispatcher builds its table from them).
  std::vector<std::shared_ptr<BoundFunctor>> bounders;

  /// Bytes held by the collider's arrays, from their capacities.
  std::size_t memoryBytes() const;

 private:
  /// An entry of the persistent array sorted along the sort axis.
  struct Entry {
    Real key;  ///< lower bound of the enlarged box on the sort axis
    BodyId id;
  };
  /// Total order (key, then id): the sorted order depends only on the bounds, never on
  /// the history of the array, so a rebuilt array sorts exactly like a persistent one.
  static bool less(const Entry& a, const Entry& b) { return a.key < b.key || (a.key == b.key && a.id < b.id); }

  void rebuild(const Scene& scene);
  void updateBounds(Scene& scene);
  void sortEntries();
  /// Sorts the array unless this run did already.
  void ensureSorted();
  /// The pairs by the sweep, as contact keys, into pairLists_.
  void sweep();
  /// The same pairs through the cell grid (built by choose()), into pairLists_.
  void gridSweep();
  /// pairLists_' keys, ascending, into keys_.
  void sortKeys();
  /// Which method this run uses (builds the grid when it may be used).
  Method choose(std::size_t n);
  /// About how many pairs the sweep would test (sampled every 16th entry).
  double sweepCandidates() const;
  /// The keys of the sweep's pairs of the entry at position k of the sorted array,
  /// appended to out.
  void sweepEntry(std::size_t k, std::vector<std::uint64_t>& out) const;
  /// The sweep's tests of the entries at positions k < m of the sorted array (min_m >=
  /// min_k holds by the order): the boxes overlap, not both fixed, the spheres overlap.
  bool entriesPair(std::size_t k, std::size_t m) const {
    if (sMin_[m] > sMax_[k]) return false;
    if (bMin_[m] > bMax_[k] || bMin_[k] > bMax_[m] || cMin_[m] > cMax_[k] || cMin_[k] > cMax_[m]) return false;
    if (sFixed_[k] != 0 && sFixed_[m] != 0) return false;  // two fixed bodies never interact
    return spheresOverlap(static_cast<std::size_t>(sId_[k]), static_cast<std::size_t>(sId_[m]));
  }
  /// The same tests of the bodies a and b (any two), from the boxes by id.
  bool bodiesPair(std::size_t a, std::size_t b) const {
    const Vector3r &la = lo_[a], &ha = hi_[a], &lb = lo_[b], &hb = hi_[b];
    if (!(la[0] <= hb[0] && lb[0] <= ha[0] && la[1] <= hb[1] && lb[1] <= ha[1] && la[2] <= hb[2] && lb[2] <= ha[2]))
      return false;
    if (fixed_[a] != 0 && fixed_[b] != 0) return false;
    return spheresOverlap(a, b);
  }
  bool spheresOverlap(std::size_t a, std::size_t b) const {
    const Real ra = reach_[a], rb = reach_[b];
    if (!(ra < kInf) || !(rb < kInf)) return true;
    return (refPos_[a] - refPos_[b]).squaredNorm() <= (ra + rb) * (ra + rb);
  }
  static constexpr Real kInf = std::numeric_limits<Real>::infinity();

  // Parameters.
  Real verletDistParam_ = -0.5;
  int sortAxis_ = 0;
  Method method_ = Method::Auto;

  // State.
  Real verletDist_ = 0;
  long long numRuns_ = 0;
  long long gridRuns_ = 0;
  // Measured seconds per tested pair (plus one per body) of each method, 0 until measured;
  // runs since the method not chosen was last measured.
  double sweepCost_ = 0, gridCost_ = 0;
  int sinceOther_ = 0;
  double buildSecs_ = 0;  ///< seconds the last grid build took
  /// Counts of tested pairs plus bodies (auto), 0 until counted, then refreshed every
  /// kExploreEvery runs (sinceCount_); the sweep's also after each sweep.
  double gridWork_ = 0, sweepWork_ = 0;
  int sinceCount_ = 0;
  bool sorted_ = false;  ///< the sorted array is this run's
  bool built_ = false;
  bool warnedNoRadius_ = false;
  bool fullSort_ = true;  ///< sort the next run with std::sort (fresh array)
  std::uint64_t bodiesVersion_ = 0;
  nlohmann::json pendingState_;  ///< from loadState(), applied in setup() after rebuild()

  std::vector<Vector3r> lo_, hi_;    ///< enlarged boxes, by body id
  std::vector<Vector3r> refPos_;     ///< position at the last bound update, by body id
  std::vector<Quaternionr> refOri_;  ///< orientation at the last bound update, by body id
  std::vector<BodyId> aspherical_;   ///< ids of aspherical bodies (rotation moves their surface)
  std::vector<Real> asphRadius_;     ///< bounding radius of each of them, at the last update
  std::vector<std::uint8_t> fixed_;  ///< by body id, refreshed at every run
  /// Bounding radius plus the farthest a body may move (Euclidean) before the next run:
  /// boxes of neighbours on a lattice overlap at their corners, spheres do not, and the
  /// narrow phase then sees a quarter of the pairs. Infinite for unbounded shapes.
  std::vector<Real> reach_;

  std::vector<Entry> order_;  ///< persistent, sorted by less()

  // The sorted array as structure of arrays for the sweep (index = position in order_).
  std::vector<Real> sMin_, sMax_;                ///< sort axis
  std::vector<Real> bMin_, bMax_, cMin_, cMax_;  ///< the two other axes
  std::vector<BodyId> sId_;
  std::vector<std::uint32_t> rank_;  ///< by body id: its position in the sorted array
  CellGrid grid_;
  std::vector<std::uint8_t> sFixed_;

  /// A run's pairs as contact keys, in lists filled in parallel (the sweep's blocks of the
  /// sorted array, the grid's chunks of cells); their order does not matter: sortKeys()
  /// puts the keys in ascending order, the same for any thread count.
  std::vector<std::vector<std::uint64_t>> pairLists_;
  std::size_t listsUsed_ = 0;
  std::vector<std::uint64_t> keys_;  ///< the run's pairs, ascending (ContactContainer::mergePairs)
  std::vector<std::uint32_t> bucketStart_, bucketFill_;
};

}  // namespace sudodem

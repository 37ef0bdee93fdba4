// SPDX-License-Identifier: GPL-3.0-or-later
#include "InsertionSortCollider.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "sudodem/Functors.hpp"
#include "sudodem/Log.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/StateIO.hpp"

namespace sudodem {

namespace {

// Below these body counts the work is too small to pay for an OpenMP parallel region.
constexpr std::size_t kParallelCheck = 4096;
constexpr std::size_t kCheckBlock = 4096;
constexpr std::size_t kParallelBounds = 1024;
constexpr std::size_t kParallelSweep = 2048;
// The sweep splits the sorted array into blocks of this many entries; the block size is a
// constant (not a function of the thread count) so the concatenated result is the same
// for any number of threads.
constexpr std::size_t kBlock = 256;
// The grid is used only when it needs at most this many cells per body (plus a constant):
// beyond, the bodies are spread thin (a few flew far away) and the sweep is the better tool.
constexpr std::size_t kCellsPerBody = 4;
// Auto: every this many runs, the method not chosen runs once to refresh its measured
// cost, unless its predicted time is more than kExploreRatio times the chosen one's.
constexpr int kExploreEvery = 16;
// The grid's pair search runs over fixed chunks of this many cells.
constexpr std::size_t kCellChunk = 1024;
constexpr double kExploreRatio = 4;
// Up to this many large bodies (not binned by the grid), their pairs among themselves are
// tested directly.
constexpr std::size_t kDirectLarge = 64;

}  // namespace

void InsertionSortCollider::declare(Declaration<InsertionSortCollider>& d) {
  d.components("bounders", &InsertionSortCollider::bounders, Kind::BoundFunctor,
               "Bo1 functors computing the exact bounds of each shape type, as in SudoDEM's constructor list; left "
               "out, the kernel picks registered ones covering the shapes present");
  d.real("verletDist", &InsertionSortCollider::verletDistParam_, -0.5,
         "Verlet margin added to every side of each body's bounding box; the broad phase runs again only when some "
         "body moved (or, if aspherical, turned) so far that its surface may leave the enlarged box. A negative value "
         "means |verletDist| times the smallest finite bounding radius among the bodies; 0 runs the broad phase "
         "at every step")
      .units("m");
  d.integer("sortAxis", &InsertionSortCollider::sortAxis_, 0,
            "axis (0 = x, 1 = y, 2 = z) along which the bounds are sorted and swept")
      .range(0, 2);
  d.choice("method", &InsertionSortCollider::method_,
           std::vector<std::pair<std::string, Method>>{
               {"auto", Method::Auto}, {"sweep", Method::Sweep}, {"grid", Method::Grid}},
           "auto",
           "how a run finds the overlapping boxes: 'sweep' along sortAxis (each body against every body of its "
           "slab; fast for sparse or thin scenes), 'grid' (uniform cells one box wide, each body against the 27 "
           "cells around its own; for dense scenes; falls back to the sweep where the bodies are spread over much "
           "more space than they fill), or 'auto': whichever the runs so far measured faster. All three give the "
           "same pairs in the same order, hence the same results");
  d.attribute("verletDist", &InsertionSortCollider::verletDist_, "the Verlet distance in use (resolved at setup)");
  d.attribute("numRuns", &InsertionSortCollider::numRuns_, "how many times the broad phase ran");
  d.attribute("gridRuns", &InsertionSortCollider::gridRuns_, "how many of those runs used the cell grid");
  d.attribute(
      "memoryBytes", [](const InsertionSortCollider& c) { return static_cast<double>(c.memoryBytes()); },
      "bytes held by the collider's arrays (from their capacities; sudodem-run --timing reports it)");
}

void InsertionSortCollider::configure() {
  if (sortAxis_ < 0 || sortAxis_ > 2) {
    throw ParamError("/sortAxis", "sortAxis must be 0, 1 or 2, not " + std::to_string(sortAxis_));
  }
  if (!std::isfinite(verletDistParam_)) throw ParamError("/verletDist", "verletDist must be finite");
}

void InsertionSortCollider::setup(Scene& scene) {
  // Resolve the effective Verlet distance early, so recorders can read it before step 0.
  rebuild(scene);
  if (pendingState_.is_null()) return;
  const std::size_t n = scene.bodies.size();
  if (pendingState_.at("bodies").get<std::size_t>() != n) {
    throw std::runtime_error("InsertionSortCollider: the checkpoint's collider state is for " +
                             pendingState_.at("bodies").dump() + " bodies, the scene has " + std::to_string(n));
  }
  state::unpackReals(pendingState_, "refPos", refPos_, n);
  state::unpackReals(pendingState_, "refOri", refOri_, n);
  state::get(pendingState_, "numRuns", numRuns_);
  state::get(pendingState_, "verletDist", verletDist_);
  bool built = false;
  state::get(pendingState_, "built", built);
  if (!built) numRuns_ = 0;
  for (std::size_t k = 0; k < aspherical_.size(); ++k) {
    asphRadius_[k] = scene.bodies.shape[static_cast<std::size_t>(aspherical_[k])]->boundingRadius();
  }
  pendingState_ = nullptr;
}

void InsertionSortCollider::saveState(nlohmann::json& out) const {
  out["bodies"] = refPos_.size();
  out["refPos"] = state::packReals(refPos_);
  out["refOri"] = state::packReals(refOri_);
  out["numRuns"] = numRuns_;
  out["verletDist"] = verletDist_;
  out["built"] = built_;
}

void InsertionSortCollider::loadState(const nlohmann::json& in) {
  for (const char* k : {"bodies", "refPos", "refOri", "numRuns", "verletDist", "built"}) (void)state::at(in, k);
  pendingState_ = in;
}

bool InsertionSortCollider::needsRun(const Scene& scene) const {
  const BodyStore& bodies = scene.bodies;
  const std::size_t n = bodies.size();
  if (numRuns_ == 0 || !built_ || scene.bodiesVersion != bodiesVersion_ || n != order_.size()) return true;
  if (!(verletDist_ > 0)) return true;
  if (n == 0) return false;

  // Largest (squared, Euclidean) displacement since the last bound update. The positions are
  // read as one flat 3 x N matrix (Eigen stores a Vector3r as three packed Reals). The
  // maximum is exact, so the parallel reduction is the same for any thread count.
  static_assert(sizeof(Vector3r) == 3 * sizeof(Real), "Vector3r must be three packed Reals");
  const Real* pos = bodies.pos.data()->data();
  const Real* ref = refPos_.data()->data();
  const auto nBlocks = static_cast<long long>((n + kCheckBlock - 1) / kCheckBlock);
  auto blockMax = [&](long long blk) {
    const std::size_t begin = static_cast<std::size_t>(blk) * kCheckBlock;
    const auto len = static_cast<Eigen::Index>(std::min(n, begin + kCheckBlock) - begin);
    const Eigen::Map<const Eigen::Matrix<Real, 3, Eigen::Dynamic>> p(pos + 3 * begin, 3, len),
        r(ref + 3 * begin, 3, len);
    return (p - r).colwise().squaredNorm().maxCoeff();
  };
  Real dmax = 0;  // squared
  // An OpenMP region costs microseconds even when serialised by an if() clause, so small
  // scenes take a plain loop.
  if (n >= kParallelCheck && scene.threads > 1) {
#pragma omp parallel for schedule(static) reduction(max : dmax)
    for (long long blk = 0; blk < nBlocks; ++blk) dmax = std::max(dmax, blockMax(blk));
  } else {
    for (long long blk = 0; blk < nBlocks; ++blk) dmax = std::max(dmax, blockMax(blk));
  }
  if (dmax > verletDist_ * verletDist_) return true;

  // Aspherical bodies: a surface point at distance <= R from the centre moves by at most
  // |dx| + 2 R sin(theta / 2) when the body also turns by theta.
  for (std::size_t k = 0; k < aspherical_.size(); ++k) {
    const auto i = static_cast<std::size_t>(aspherical_[k]);
    const Quaternionr& q = bodies.ori[i];
    const Quaternionr& q0 = refOri_[i];
    const Real radius = asphRadius_[k];
    if (!std::isfinite(radius)) {
      if (q.coeffs() != q0.coeffs()) return true;
      continue;
    }
    const Quaternionr rel = q * q0.conjugate();
    const Real norm = rel.norm();
    const Real halfSine = norm > 0 ? rel.vec().norm() / norm : Real(0);
    if ((bodies.pos[i] - refPos_[i]).norm() + 2 * radius * halfSine > verletDist_) return true;
  }
  return false;
}

void InsertionSortCollider::run(Scene& scene) {
  if (!needsRun(scene)) return;
  if (!built_ || scene.bodiesVersion != bodiesVersion_ || scene.bodies.size() != order_.size()) rebuild(scene);
  updateBounds(scene);
  // The sorted array serves the sweep (and auto's count of its pairs): a run through the
  // grid leaves it as it was, and the next sort has more to do; the order is total, so the
  // array is the same either way.
  sorted_ = false;
  const std::size_t n = order_.size();
  const Method m = choose(n);
  if (m == Method::Sweep || grid_.large().size() > kDirectLarge) ensureSorted();
  const auto t0 = std::chrono::steady_clock::now();
  if (m == Method::Grid) {
    gridSweep();
    ++gridRuns_;
  } else {
    sweep();
  }
  if (method_ == Method::Auto) {
    // Seconds per tested pair and body: the model by which the next runs choose.
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // The counts choose() made for this run, the sweep's made here if choose() did not need it.
    if (m == Method::Grid) {
      gridCost_ = (secs + buildSecs_) / gridWork_;
    } else {
      sweepWork_ = sweepCandidates() + static_cast<double>(n) + 1;
      sweepCost_ = secs / sweepWork_;
      sinceCount_ = 0;
    }
  }
  sortKeys();
  // Contacts not found again are dropped unless real (the law ends those); a contact naming
  // a body that no longer exists is dropped whatever its state.
  const auto nb = static_cast<BodyId>(n);
  scene.contacts.mergePairs(
      keys_, [nb](const Contact& c) { return c.id1 >= 0 && c.id2 >= 0 && c.id1 < nb && c.id2 < nb && c.isReal(); });
  ++numRuns_;
}

void InsertionSortCollider::finish(Scene& scene) {
  std::ostringstream msg;
  msg << "InsertionSortCollider: the broad phase ran " << numRuns_ << " times in " << scene.iter
      << " steps (verletDist = " << verletDist_ << " m), " << gridRuns_ << " of them through the cell grid";
  log::debug(msg.str());
}

void InsertionSortCollider::rebuild(const Scene& scene) {
  const BodyStore& bodies = scene.bodies;
  const std::size_t n = bodies.size();

  // Every body needs a Bo1 functor; checked here, outside the parallel bound update.
  for (std::size_t i = 0; i < n; ++i) {
    const int st = bodies.shapeType[i];
    if (st < 0 || static_cast<std::size_t>(st) >= scene.boundFunctors.size() ||
        scene.boundFunctors[static_cast<std::size_t>(st)] == nullptr) {
      const auto& shape = bodies.shape[i];
      throw ParamError("/bounders", "no bound functor (Bo1) for body " + std::to_string(i) + " (shape " +
                                        (shape && !shape->typeName.empty() ? shape->typeName
                                                                           : "of type index " + std::to_string(st)) +
                                        "); add one to 'bounders'");
    }
  }

  // Effective Verlet distance.
  Real v = verletDistParam_;
  if (v < 0) {
    Real rmin = std::numeric_limits<Real>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      const Real r = bodies.shape[i]->boundingRadius();
      if (std::isfinite(r) && r > 0) rmin = std::min(rmin, r);
    }
    if (std::isfinite(rmin)) {
      v = -verletDistParam_ * rmin;
    } else {
      v = 0;
      if (n != 0 && !warnedNoRadius_) {
        warnedNoRadius_ = true;
        log::warn(
            "InsertionSortCollider: verletDist < 0 asks for a multiple of the smallest bounding radius, but no body "
            "has a finite one; using verletDist = 0 (the broad phase runs at every step)");
      }
    }
  }
  if (v != verletDist_ || !built_) {
    std::ostringstream msg;
    msg << "InsertionSortCollider: verletDist = " << v << " m";
    log::debug(msg.str());
  }
  verletDist_ = v;

  lo_.resize(n);
  hi_.resize(n);
  refPos_.resize(n);
  refOri_.resize(n);
  fixed_.resize(n);
  aspherical_.clear();
  asphRadius_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (bodies.aspherical[i] != 0) aspherical_.push_back(static_cast<BodyId>(i));
  }
  asphRadius_.resize(aspherical_.size());

  // A fresh array in id order; sortEntries() sorts it fully (std::sort) on the first run.
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[i] = Entry{0, static_cast<BodyId>(i)};
  sMin_.resize(n);
  sMax_.resize(n);
  bMin_.resize(n);
  bMax_.resize(n);
  cMin_.resize(n);
  cMax_.resize(n);
  sId_.resize(n);
  rank_.resize(n);
  sFixed_.resize(n);
  reach_.resize(n);

  built_ = true;
  bodiesVersion_ = scene.bodiesVersion;
  fullSort_ = true;
  gridWork_ = sweepWork_ = 0;  // counted again for the new bodies
}

void InsertionSortCollider::updateBounds(Scene& scene) {
  BodyStore& bodies = scene.bodies;
  const std::size_t n = bodies.size();
  const auto nn = static_cast<long long>(n);
  const Real v = verletDist_;
  const Vector3r margin = Vector3r::Constant(v);
  auto update = [&](long long ii) {
    const auto i = static_cast<std::size_t>(ii);
    scene.boundFunctors[static_cast<std::size_t>(bodies.shapeType[i])]->invoke(scene, static_cast<BodyId>(ii));
    // Infinite bounds (walls) stay infinite: -inf - v = -inf.
    lo_[i] = bodies.aabbMin[i] - margin;
    hi_[i] = bodies.aabbMax[i] + margin;
    refPos_[i] = bodies.pos[i];
    refOri_[i] = bodies.ori[i];
    fixed_[i] = bodies.isFixed(static_cast<BodyId>(ii)) ? 1 : 0;
    // A body triggers a new run once it moved (or a surface point of it moved) farther than
    // v, so until then its surface stays within v of where it was: the pair test is that
    // of LAMMPS's neighbour list with a skin of 2 v.
    // A Bo1 functor may enlarge the box beyond the shape (aabbEnlargeFactor): the sphere
    // must then cover the box's half-extent too.
    const Vector3r half = 0.5 * (bodies.aabbMax[i] - bodies.aabbMin[i]);
    reach_[i] = std::max(bodies.shape[i]->boundingRadius(), half.maxCoeff()) + v;
  };
  if (n >= kParallelBounds) {
#pragma omp parallel for schedule(static)
    for (long long ii = 0; ii < nn; ++ii) update(ii);
  } else {
    for (long long ii = 0; ii < nn; ++ii) update(ii);
  }
  for (std::size_t k = 0; k < aspherical_.size(); ++k) {
    asphRadius_[k] = bodies.shape[static_cast<std::size_t>(aspherical_[k])]->boundingRadius();
  }
  const auto axis = static_cast<Eigen::Index>(sortAxis_);
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isnan(lo_[i][axis])) {
      throw std::runtime_error("InsertionSortCollider: body " + std::to_string(i) +
                               " has a NaN bound (is its position finite?)");
    }
  }
}

void InsertionSortCollider::ensureSorted() {
  if (sorted_) return;
  sortEntries();
  sorted_ = true;
}

void InsertionSortCollider::sortEntries() {
  const std::size_t n = order_.size();
  const auto axis = static_cast<Eigen::Index>(sortAxis_);
  for (auto& e : order_) e.key = lo_[static_cast<std::size_t>(e.id)][axis];

  if (fullSort_) {
    std::sort(order_.begin(), order_.end(), less);
    fullSort_ = false;
  } else {
    // Insertion sort: the array is nearly sorted between runs, so this is ~O(N). If the
    // bodies were shuffled (many shifts), finish with std::sort: the order is total, so
    // both give the same array.
    const std::size_t limit = 16 * n + 1024;
    std::size_t shifts = 0;
    for (std::size_t k = 1; k < n; ++k) {
      const Entry e = order_[k];
      std::size_t j = k;
      while (j > 0 && less(e, order_[j - 1])) {
        order_[j] = order_[j - 1];
        --j;
      }
      order_[j] = e;
      shifts += k - j;
      if (shifts > limit) {
        std::sort(order_.begin(), order_.end(), less);
        break;
      }
    }
  }

  const auto b = static_cast<Eigen::Index>((sortAxis_ + 1) % 3);
  const auto c = static_cast<Eigen::Index>((sortAxis_ + 2) % 3);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(order_[k].id);
    sId_[k] = order_[k].id;
    rank_[i] = static_cast<std::uint32_t>(k);
    sMin_[k] = order_[k].key;
    sMax_[k] = hi_[i][axis];
    bMin_[k] = lo_[i][b];
    bMax_[k] = hi_[i][b];
    cMin_[k] = lo_[i][c];
    cMax_[k] = hi_[i][c];
    sFixed_[k] = fixed_[i];
  }
}

void InsertionSortCollider::sweepEntry(std::size_t k, std::vector<std::uint64_t>& out) const {
  const std::size_t n = sId_.size();
  const Real hi = sMax_[k];
  // Every later entry has min >= this min; it overlaps on the sort axis iff min <= hi.
  for (std::size_t m = k + 1; m < n && sMin_[m] <= hi; ++m) {
    if (entriesPair(k, m)) out.push_back(ContactContainer::key(sId_[k], sId_[m]));
  }
}

void InsertionSortCollider::sweep() {
  const std::size_t n = sId_.size();
  const auto nBlocks = static_cast<long long>((n + kBlock - 1) / kBlock);
  if (pairLists_.size() < static_cast<std::size_t>(nBlocks)) pairLists_.resize(static_cast<std::size_t>(nBlocks));
  listsUsed_ = static_cast<std::size_t>(nBlocks);
  auto sweepBlock = [&](long long blk) {
    auto& out = pairLists_[static_cast<std::size_t>(blk)];
    out.clear();
    const std::size_t begin = static_cast<std::size_t>(blk) * kBlock;
    const std::size_t end = std::min(n, begin + kBlock);
    for (std::size_t k = begin; k < end; ++k) sweepEntry(k, out);
  };
  if (n >= kParallelSweep) {
#pragma omp parallel for schedule(dynamic, 1)
    for (long long blk = 0; blk < nBlocks; ++blk) sweepBlock(blk);
  } else {
    for (long long blk = 0; blk < nBlocks; ++blk) sweepBlock(blk);
  }
}

void InsertionSortCollider::gridSweep() {
  const std::size_t n = sId_.size();
  const std::vector<BodyId>& large = grid_.large();
  grid_.bindSpheres(refPos_, reach_, fixed_);

  // Pairs of binned bodies, cell chunk by cell chunk; then one list for the pairs with a
  // large body (few of them: walls, the odd big grain).
  const std::size_t numCells = grid_.numCells();
  const std::size_t nChunks = (numCells + kCellChunk - 1) / kCellChunk;
  if (pairLists_.size() < nChunks + 1) pairLists_.resize(nChunks + 1);
  listsUsed_ = nChunks + 1;
  auto chunk = [&](long long ch) {
    const std::size_t first = static_cast<std::size_t>(ch) * kCellChunk;
    grid_.collectPairs(first, std::min(numCells, first + kCellChunk), pairLists_[static_cast<std::size_t>(ch)]);
  };
  const auto nch = static_cast<long long>(nChunks);
  if (n >= kParallelSweep) {
#pragma omp parallel for schedule(dynamic, 1)
    for (long long ch = 0; ch < nch; ++ch) chunk(ch);
  } else {
    for (long long ch = 0; ch < nch; ++ch) chunk(ch);
  }

  // A large body against the binned ones: the cells its box reaches (a wall: a layer of
  // cells). Large against large: each pair directly while they are few, else along the
  // large body's slab as the sweep does.
  auto& withLarge = pairLists_[nChunks];
  withLarge.clear();
  for (const BodyId j : large) {
    const auto i = static_cast<std::size_t>(j);
    grid_.collectPairsWith(j, lo_[i], hi_[i], refPos_[i], reach_[i], fixed_[i] != 0, withLarge);
  }
  if (large.size() <= kDirectLarge) {
    for (std::size_t a = 0; a < large.size(); ++a) {
      for (std::size_t b = a + 1; b < large.size(); ++b) {
        if (bodiesPair(static_cast<std::size_t>(large[a]), static_cast<std::size_t>(large[b])))
          withLarge.push_back(ContactContainer::key(large[a], large[b]));
      }
    }
  } else {
    std::vector<std::uint64_t> slab;
    for (const BodyId j : large) {
      slab.clear();
      sweepEntry(rank_[static_cast<std::size_t>(j)], slab);
      for (const std::uint64_t key : slab) {
        const auto a = static_cast<BodyId>(key >> 32), b = static_cast<BodyId>(key & 0xffffffffu);
        if (!grid_.binned(static_cast<std::size_t>(a)) && !grid_.binned(static_cast<std::size_t>(b)))
          withLarge.push_back(key);
      }
    }
  }
}

void InsertionSortCollider::sortKeys() {
  // Ascending keys (the order of the contact list): a counting sort by the first body, each
  // body's few partners then sorted. The lists' order does not matter, only their contents.
  const std::size_t n = order_.size();
  bucketStart_.assign(n + 1, 0);
  std::size_t total = 0;
  for (std::size_t l = 0; l < listsUsed_; ++l) {
    for (const std::uint64_t key : pairLists_[l]) ++bucketStart_[(key >> 32) + 1];
    total += pairLists_[l].size();
  }
  for (std::size_t k = 0; k < n; ++k) bucketStart_[k + 1] += bucketStart_[k];
  keys_.resize(total);
  bucketFill_.assign(bucketStart_.begin(), bucketStart_.end() - 1);
  for (std::size_t l = 0; l < listsUsed_; ++l) {
    for (const std::uint64_t key : pairLists_[l]) keys_[bucketFill_[key >> 32]++] = key;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const auto b = keys_.begin() + static_cast<std::ptrdiff_t>(bucketStart_[k]);
    const auto e = keys_.begin() + static_cast<std::ptrdiff_t>(bucketStart_[k + 1]);
    // Insertion sort: a body has a handful of partners after it.
    for (auto it = b + (b != e ? 1 : 0); it < e; ++it) {
      const std::uint64_t v = *it;
      auto j = it;
      while (j != b && *(j - 1) > v) {
        *j = *(j - 1);
        --j;
      }
      *j = v;
    }
  }
}

double InsertionSortCollider::sweepCandidates() const {
  const std::size_t n = sMin_.size();
  double sum = 0;
  constexpr std::size_t kStride = 16;
  for (std::size_t k = 0; k < n; k += kStride) {
    const auto last = std::upper_bound(sMin_.begin() + static_cast<std::ptrdiff_t>(k), sMin_.end(), sMax_[k]);
    sum += static_cast<double>(last - sMin_.begin()) - static_cast<double>(k) - 1;
  }
  return sum * static_cast<double>(kStride);
}

InsertionSortCollider::Method InsertionSortCollider::choose(std::size_t n) {
  if (method_ == Method::Sweep || n < 2) return Method::Sweep;
  const auto t0 = std::chrono::steady_clock::now();
  const bool built = grid_.build(lo_, hi_, kCellsPerBody * n + 1024);
  buildSecs_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!built) return Method::Sweep;
  if (method_ == Method::Grid) return Method::Grid;
  // Predicted seconds of each method: measured cost per tested pair and body times this
  // run's counts. An unmeasured method is tried first (the grid before the sweep).
  const double nn = static_cast<double>(n);
  // The counts change slowly: refreshed every kExploreEvery runs only (the sweep's needs
  // the sorted array, which most runs through the grid then do not sort).
  const bool recount = gridCost_ == 0 || sweepWork_ == 0 || ++sinceCount_ >= kExploreEvery;
  // Per body: the binning, and the pairs with the large bodies (a layer of cells per wall).
  if (recount) gridWork_ = grid_.candidatePairs() + 2 * nn + 1;
  const double gridWork = gridWork_;
  if (gridCost_ == 0) return Method::Grid;
  if (recount) {
    ensureSorted();
    sweepWork_ = sweepCandidates() + nn + 1;
    sinceCount_ = 0;
  }
  const double sweepWork = sweepWork_;
  const double tGrid = gridCost_ * gridWork;
  if (sweepCost_ == 0) {
    // The sweep is tried once unless it would test far more pairs than the grid.
    return sweepWork < kExploreRatio * gridWork ? Method::Sweep : Method::Grid;
  }
  const double tSweep = sweepCost_ * sweepWork;
  const Method best = tGrid <= tSweep ? Method::Grid : Method::Sweep;
  const double ratio = best == Method::Grid ? tSweep / tGrid : tGrid / tSweep;
  if (++sinceOther_ >= kExploreEvery && ratio < kExploreRatio) {
    sinceOther_ = 0;
    return best == Method::Grid ? Method::Sweep : Method::Grid;
  }
  return best;
}

std::size_t InsertionSortCollider::memoryBytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t sum = bytes(lo_) + bytes(hi_) + bytes(refPos_) + bytes(refOri_) + bytes(aspherical_) +
                    bytes(asphRadius_) + bytes(fixed_) + bytes(reach_) + bytes(order_) + bytes(sMin_) + bytes(sMax_) +
                    bytes(bMin_) + bytes(bMax_) + bytes(cMin_) + bytes(cMax_) + bytes(sId_) + bytes(sFixed_) +
                    bytes(pairLists_) + bytes(rank_) + grid_.memoryBytes() + bytes(keys_) + bytes(bucketStart_) +
                    bytes(bucketFill_);
  for (const auto& l : pairLists_) sum += bytes(l);
  return sum;
}

}  // namespace sudodem

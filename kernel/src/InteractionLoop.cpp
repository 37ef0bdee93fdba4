// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/InteractionLoop.hpp"

#include <omp.h>
#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <type_traits>

#include "sudodem/kernel/Dispatcher.hpp"

namespace sudodem {

void InteractionLoop::declare(Declaration<InteractionLoop>& d) {
  d.components("geometry", &InteractionLoop::geometry, Kind::GeomFunctor,
               "Ig2 functors, as in SudoDEM; left out, the kernel picks registered ones covering the shapes present");
  d.components("physics", &InteractionLoop::physics, Kind::PhysFunctor,
               "Ip2 functors; left out, the kernel picks registered ones covering the materials present");
  d.components("laws", &InteractionLoop::laws, Kind::LawFunctor,
               "contact laws; left out, the kernel picks registered ones covering the geometry/physics pairs");
  d.attribute("realContacts", &InteractionLoop::real_, "contacts whose bodies touched at the last step");
  d.attribute("potentialContacts", &InteractionLoop::potential_, "pairs whose bounds overlapped at the last step");
}

namespace {

using Clock = std::chrono::steady_clock;

// A sampled call is timed with the processor's time-stamp counter where there is one: it
// costs a third of a steady_clock read (11 against 29 ns on the reference host, a KVM
// guest), which the sampled figures would otherwise carry. It is converted to seconds by
// the steady clock over the whole run.
#if defined(__x86_64__) || defined(__i386__)
inline std::uint64_t ticks() { return __rdtsc(); }
#else
inline std::uint64_t ticks() { return static_cast<std::uint64_t>(Clock::now().time_since_epoch().count()); }
#endif

/// One thread's per-functor counts. A scene has a handful of functors: rows in a fixed
/// array, and the row of the previous call of each kind tried first (one comparison for
/// most calls: counting must not cost more than the cheap calls it counts).
struct ThreadTally {
  static constexpr int kMaxRows = 32;
  InteractionLoop::FunctorTiming rows[kMaxRows];
  int count = 0;
  InteractionLoop::FunctorTiming* last[3] = {nullptr, nullptr, nullptr};
  InteractionLoop::FunctorTiming overflow;  ///< past kMaxRows functors (not reported)
  InteractionLoop::FunctorTiming& row(const Component* f, int kind) {
    InteractionLoop::FunctorTiming* l = last[kind];
    if (l != nullptr && l->functor == f) return *l;
    return find(f, kind);
  }
  [[gnu::noinline]] InteractionLoop::FunctorTiming& find(const Component* f, int kind) {
    static constexpr char kKinds[3] = {'G', 'P', 'L'};
    for (int i = 0; i < count; ++i) {
      if (rows[i].functor == f) return *(last[kind] = &rows[i]);
    }
    if (count == kMaxRows) return overflow;
    rows[count] = {f, kKinds[kind], 0, 0, 0.0};
    return *(last[kind] = &rows[count++]);
  }
  std::vector<InteractionLoop::FunctorTiming> list() const { return {rows, rows + count}; }
};

/// The body arrays prefetchContact reads, taken once per loop: through the scene, each
/// use reloaded the pointers after the step's stores (which may alias anything).
struct BodyArrays {
  const Vector3r* pos;
  const Vector3r* vel;
  const Vector3r* angVel;
  const Real* radius;
  explicit BodyArrays(const BodyStore& b)
      : pos(b.pos.data()), vel(b.vel.data()), angVel(b.angVel.data()), radius(b.radius.data()) {}
};

/// Asks the memory for what contact c's step will read, a few contacts before it runs:
/// the bodies' state (body 2 is far in the arrays from body 1, whose contacts are
/// adjacent) and, for a touching pair, its geometry and physics objects, which lie on the
/// heap in the order the contacts first touched, not in contact order. In a dynamic scene
/// these are cache misses the loop otherwise waits for one after the other (perf, pour-20k:
/// the first loads of the geometry and of the physics were a quarter of the sphere step).
/// Only addresses are formed here; nothing is loaded but the contact itself.
[[gnu::always_inline]] inline void prefetchContact(const BodyArrays& b, const Contact& c) {
  const auto i2 = static_cast<std::size_t>(c.id2);
  __builtin_prefetch(b.pos + i2);
  const IGeom* g = c.geom.get();
  if (g == nullptr) {
    __builtin_prefetch(b.radius + i2);
    return;
  }
  // Every other line of the geometry and the physics (ScGeom 224 B, FrictPhys 160 B): the
  // processor's adjacent-line prefetch brings the rest. Each prefetch is an instruction
  // spent also where everything is in cache already (a settled packing).
  const auto gl = reinterpret_cast<std::uintptr_t>(g);
  __builtin_prefetch(reinterpret_cast<const void*>(gl), 1);
  __builtin_prefetch(reinterpret_cast<const void*>(gl + 128), 1);
  const auto pl = reinterpret_cast<std::uintptr_t>(c.phys.get());
  __builtin_prefetch(reinterpret_cast<const void*>(pl), 1);
  __builtin_prefetch(reinterpret_cast<const void*>(pl + 128), 1);
  __builtin_prefetch(b.vel + i2);
  __builtin_prefetch(b.angVel + i2);
}

/// Whether the real contacts' geometry objects lie scattered on the heap: more than a
/// quarter of them more than 1 KiB from the previous real contact's. Allocated in contact
/// order (a settled packing: all at the first step), one follows the other (~400 B with its
/// physics) and the processor's own prefetch streams them, so that the prefetch
/// instructions would only cost (5 % of a step on spheres-grid-20); made over time in a
/// flowing scene, each is a cache miss. Only where the loop fetches from, never what it
/// computes, depends on this.
bool scatteredRecords(const ContactContainer& contacts) {
  std::size_t real = 0, far = 0;
  std::uintptr_t previous = 0;
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const IGeom* g = contacts[k].geom.get();
    if (g == nullptr) continue;
    const auto at = reinterpret_cast<std::uintptr_t>(g);
    ++real;
    far += at - previous + 1024 > 2048 ? 1 : 0;
    previous = at;
  }
  return far * 4 > real;
}

}  // namespace

void InteractionLoop::mergeTally(const std::vector<FunctorTiming>& rows) {
  for (const auto& r : rows) {
    auto it =
        std::find_if(timing_.begin(), timing_.end(), [&](const FunctorTiming& t) { return t.functor == r.functor; });
    if (it == timing_.end()) {
      timing_.push_back(r);
    } else {
      it->calls += r.calls;
      it->sampledCalls += r.sampledCalls;
      it->sampledTicks += r.sampledTicks;
    }
  }
}

double InteractionLoop::functorSeconds(const FunctorTiming& r) const {
  if (r.sampledCalls == 0 || tickSpan_ <= 0) return 0;
  const double net = std::max(0.0, r.sampledTicks - static_cast<double>(r.sampledCalls) * tickOverhead_);
  return net * (clockSpan_ / tickSpan_) * static_cast<double>(r.calls) / static_cast<double>(r.sampledCalls);
}

void InteractionLoop::calibrateTicks(bool end) {
  const double now = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
  const std::uint64_t tk = ticks();
  if (!end) {
    if (clock0_ != 0) return;
    clock0_ = now;
    tick0_ = tk;
    // The cost of reading the counter, which every sampled interval includes once.
    std::uint64_t best = ~std::uint64_t{0};
    for (int i = 0; i < 64; ++i) {
      const std::uint64_t a = ticks();
      best = std::min(best, ticks() - a);
    }
    tickOverhead_ = static_cast<double>(best);
    return;
  }
  clockSpan_ = now - clock0_;
  tickSpan_ = static_cast<double>(tk - tick0_);
}

void InteractionLoop::run(Scene& scene) {
  if (dispatcher_ == nullptr) throw std::logic_error("InteractionLoop without dispatch tables");
  if (timing) calibrateTicks(false);
  auto& contacts = scene.contacts;
  const auto n = static_cast<long long>(contacts.size());
  const Dispatcher& dispatch = *dispatcher_;
  // The (Ig2, law) pairs that run as one fused call (a handful at most, usually one). Not
  // with --timing, which times each functor on its own: the fused step computes the same.
  const Dispatcher::FusedPair* fused = dispatch.fused().data();
  const std::size_t nFused = timing ? 0 : dispatch.fused().size();
  auto fusedStepOf = [fused, nFused](const Contact& c) -> FusedContactStep {
    for (std::size_t i = 0; i < nFused; ++i) {
      if (fused[i].ig2 == c.ig2 && fused[i].law == c.law) return fused[i].step;
    }
    return nullptr;
  };
  // The contact's physics from its Ip2, at its first touch.
  auto makePhysics = [&](Contact& c) {
    const Material& m1 = scene.materialOf(c.id1);
    const Material& m2 = scene.materialOf(c.id2);
    if (c.ip2Swapped)
      c.ip2->invoke(scene, m2, m1, c);
    else
      c.ip2->invoke(scene, m1, m2, c);
    c.iterMadeReal = scene.iter;
  };
  // Timed: every call counted, one contact in kSampleEvery timed (a clock read
  // costs about as much as a sphere contact, so timing them all would double the loop).
  auto one = [&](long long k, ThreadTally* tally, auto timedLoop) {
    constexpr bool kTimed = decltype(timedLoop)::value;
    Contact& c = contacts[static_cast<std::size_t>(k)];
    if (c.ig2 == nullptr && !dispatch.resolve(scene, c)) return;
    if constexpr (!kTimed) {
      if (FusedContactStep step = fusedStepOf(c)) {
        switch (step(scene, c, *c.ig2, *c.law)) {
          case FusedOutcome::Kept:
            return;
          case FusedOutcome::Apart:
            if (c.geom || c.phys) c.reset();
            return;
          case FusedOutcome::Ended:
            c.reset();
            return;
          case FusedOutcome::NeedsPhysics:
            makePhysics(c);
            if (!c.law->invoke(scene, c)) c.reset();
            return;
        }
      }
    }
    // The sampled contacts are spread pseudo-randomly (the top bits of a multiplicative
    // hash of the index): every 16th in order would follow the collider's pattern of pair
    // types. One in 64: a counter read stalls the overlap of the neighbouring contacts'
    // cache misses, and one in 16 cost the loop 15-20 %.
    const bool timed = kTimed && ((static_cast<std::uint64_t>(k) * 0x9E3779B97F4A7C15ull) >> (64 - kSampleShift)) == 0;
    std::uint64_t t0 = 0;
    if (timed) t0 = ticks();
    // Counts the call of `functor` (kind 0 Ig2, 1 Ip2, 2 law) and, if sampled, its time since t0.
    auto tallied = [&]([[maybe_unused]] const Component* functor, [[maybe_unused]] int kind) {
      if constexpr (kTimed) {
        auto& r = tally->row(functor, kind);
        ++r.calls;
        if (timed) {
          const std::uint64_t t1 = ticks();
          ++r.sampledCalls;
          r.sampledTicks += static_cast<double>(t1 - t0);
          t0 = t1;
        }
      }
    };
    const bool touching = c.ig2->invoke(scene, c);
    tallied(c.ig2, 0);
    if (!touching) {
      if (c.geom || c.phys) c.reset();
      return;
    }
    if (!c.phys) {
      makePhysics(c);
      tallied(c.ip2, 1);
    }
    const LawFunctor* law = c.law;
    const bool keep = law->invoke(scene, c);
    tallied(law, 2);
    if (!keep) {
      // The law ends the contact: history goes; the collider removes the pair once the
      // bounds separate, or it becomes real again.
      c.reset();
    }
  };
  std::size_t real = 0;
  // The contacts' layout changes slowly (new touches, the collider's sort): looked at
  // every 64 steps, a pass over the contact records (a few percent of a step's loop).
  if (prefetchCheckedAt_ < 0 || scene.iter < prefetchCheckedAt_ || scene.iter - prefetchCheckedAt_ >= 64) {
    prefetch_ = scatteredRecords(contacts);
    prefetchCheckedAt_ = scene.iter;
  }
  // Far enough ahead for a miss to arrive (4 to 24 gave the same on pour-20k).
  const long long ahead = prefetch_ ? 8 : 0;
  const BodyArrays arrays(scene.bodies);
  // An OpenMP region costs microseconds even when it runs on one thread (an if() clause
  // does not avoid that): small scenes take the plain loop.
  const bool parallel = n > 512 && scene.threads > 1 && gather_.prepare(scene, scene.threads);
  if (parallel) {
    // The contacts in one consecutive chunk per thread: each thread sums the bodies only
    // its chunk touches as it goes, and records the forces for the bodies it shares with
    // another chunk, which sum them after the loop (ContactGather). Results do not depend
    // on the chunks: every body sums its contacts in contact order.
    std::vector<ThreadTally> tallies(timing ? static_cast<std::size_t>(gather_.chunks()) : 0);
    const int chunks = gather_.chunks();
    chunkSeconds_.resize(static_cast<std::size_t>(chunks));
    double* seconds = chunkSeconds_.data();
    long long realCount = 0;
    auto loop = [&](auto timedLoop) {
#pragma omp parallel num_threads(chunks) reduction(+ : realCount)
      {
        const int threads = omp_get_num_threads();
        // Fewer threads than chunks (an OpenMP limit): a thread runs several chunks.
        for (int ch = omp_get_thread_num(); ch < chunks; ch += threads) {
          ThreadTally* tally = nullptr;
          if constexpr (decltype(timedLoop)::value) tally = &tallies[static_cast<std::size_t>(ch)];
          const auto started = std::chrono::steady_clock::now();
          const auto end = static_cast<long long>(gather_.chunkBegin(ch + 1));
          for (auto k = static_cast<long long>(gather_.chunkBegin(ch)); k < end; ++k) {
            if (ahead != 0 && k + ahead < end) prefetchContact(arrays, contacts[static_cast<std::size_t>(k + ahead)]);
            one(k, tally, timedLoop);
            const Contact& c = contacts[static_cast<std::size_t>(k)];
            realCount += c.isReal() ? 1 : 0;
            gather_.add(scene, static_cast<std::size_t>(k), c);
          }
          seconds[ch] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        }
#pragma omp barrier
        gather_.addShared(scene);
      }
    };
    if (timing)
      loop(std::true_type{});
    else
      loop(std::false_type{});
    for (const auto& tl : tallies) mergeTally(tl.list());
    gather_.balance(seconds);
    real = static_cast<std::size_t>(realCount);
  } else {
    // One thread: the same sums in the same (contact) order, while the contact's physics
    // is still in cache, instead of a second pass that fetches it again.
    auto serial = [&](ThreadTally* tally, auto timedLoop) {
      for (long long k = 0; k < n; ++k) {
        if (ahead != 0 && k + ahead < n) prefetchContact(arrays, contacts[static_cast<std::size_t>(k + ahead)]);
        one(k, tally, timedLoop);
        const Contact& c = contacts[static_cast<std::size_t>(k)];
        if (!c.isReal()) continue;
        ++real;
        ContactGather::add(scene, c);
      }
    };
    if (timing) {
      ThreadTally tally;
      serial(&tally, std::true_type{});
      mergeTally(tally.list());
    } else {
      serial(nullptr, std::false_type{});
    }
  }
  real_ = real;
  potential_ = contacts.size() - real;
  if (timing) calibrateTicks(true);
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
// The cross-core round trip of this host, for `make bench` (scenes/bench/bench.py): two
// threads, pinned to CPUs 0 and 1, hand a counter back and forth through one cache line.
// A virtual machine's two CPUs may share a core complex's cache or sit on different ones,
// and the host may move them: the same build then runs two threads 1.7x or 1.15x faster
// than one (docs/performance.md). The figure tells which case a bench run saw.
// Prints "round-trip-ns <median of 7 samples>", or "round-trip-ns n/a" on one CPU.
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

namespace {

bool pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof(set), &set) == 0;
}

// Nanoseconds per round trip over `trips` hand-overs each way.
double sample(int trips) {
  alignas(64) std::atomic<long> turn{0};
  std::thread partner([&] {
    pin(1);
    for (long i = 0; i < trips; ++i) {
      while (turn.load(std::memory_order_acquire) != 2 * i + 1) {
      }
      turn.store(2 * i + 2, std::memory_order_release);
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < trips; ++i) {
    turn.store(2 * i + 1, std::memory_order_release);
    while (turn.load(std::memory_order_acquire) != 2 * i + 2) {
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  partner.join();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / trips;
}

}  // namespace

int main() {
  if (std::thread::hardware_concurrency() < 2 || !pin(0)) {
    std::puts("round-trip-ns n/a");
    return 0;
  }
  std::vector<double> ns;
  for (int k = 0; k < 7; ++k) ns.push_back(sample(200000));
  std::sort(ns.begin(), ns.end());
  std::printf("round-trip-ns %.0f\n", ns[ns.size() / 2]);
  return 0;
}

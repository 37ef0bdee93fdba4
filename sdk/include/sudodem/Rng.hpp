// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace sudodem {

/// xoshiro256** seeded by splitmix64 (Blackman & Vigna): the same stream on every platform
/// and compiler, unlike std:: distributions, so scenes are reproducible from their seed.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) { reseed(seed); }

  void reseed(std::uint64_t seed) {
    std::uint64_t x = seed;
    for (auto& w : s_) {
      x += 0x9E3779B97F4A7C15ULL;
      std::uint64_t z = x;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
      w = z ^ (z >> 31);
    }
    haveSpare_ = false;
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform01(); }

  /// Normal deviate (Marsaglia's polar method).
  double normal(double mean, double sigma) {
    if (haveSpare_) {
      haveSpare_ = false;
      return mean + sigma * spare_;
    }
    double u, v, s;
    do {
      u = 2.0 * uniform01() - 1.0;
      v = 2.0 * uniform01() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * f;
    haveSpare_ = true;
    return mean + sigma * u * f;
  }

  /// The whole state, for checkpoints: a stream restored with setState() continues with the
  /// numbers the saved one would have drawn.
  struct State {
    std::array<std::uint64_t, 4> words{};
    double spare = 0;
    bool haveSpare = false;
  };
  State state() const { return {{s_[0], s_[1], s_[2], s_[3]}, spare_, haveSpare_}; }
  void setState(const State& st) {
    for (int k = 0; k < 4; ++k) s_[k] = st.words[static_cast<std::size_t>(k)];
    spare_ = st.spare;
    haveSpare_ = st.haveSpare;
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4]{};
  double spare_ = 0;
  bool haveSpare_ = false;
};

}  // namespace sudodem

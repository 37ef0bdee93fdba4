// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sudodem/Rng.hpp"

namespace sudodem {
namespace {

// An independent transcription of splitmix64 and xoshiro256** (Blackman & Vigna,
// https://prng.di.unimi.it/): the stream scenes are reproduced from must never change.
struct ReferenceXoshiro {
  std::uint64_t s[4];
  static std::uint64_t splitmix(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  explicit ReferenceXoshiro(std::uint64_t seed) {
    std::uint64_t st = seed;
    for (auto& w : s) w = splitmix(st);
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s[1] * 5, 7) * 9;
    const std::uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
  }
};

TEST(Rng, ReferenceSplitmixMatchesThePublishedValue) {
  // splitmix64 from state 0: first output 0xe220a8397b1dcdaf (widely published).
  std::uint64_t st = 0;
  EXPECT_EQ(ReferenceXoshiro::splitmix(st), 0xe220a8397b1dcdafULL);
}

TEST(Rng, StreamIsXoshiro256StarStarSeededBySplitmix64) {
  for (std::uint64_t seed : {0ULL, 1ULL, 42ULL, 0xdeadbeefULL, ~0ULL}) {
    Rng rng(seed);
    ReferenceXoshiro ref(seed);
    for (int i = 0; i < 100; ++i) ASSERT_EQ(rng.next(), ref.next()) << "seed " << seed << ", draw " << i;
  }
}

TEST(Rng, UniformAndNormalAreDerivedFromTheStreamAsDocumented) {
  // uniform01: the top 53 bits times 2^-53. normal: Marsaglia's polar method, which makes
  // two deviates from one accepted (u, v) pair and returns the second one next time.
  ReferenceXoshiro ref(2718);
  auto u01 = [&] { return static_cast<double>(ref.next() >> 11) * 0x1.0p-53; };
  std::vector<double> expected;
  while (expected.size() < 10) {
    expected.push_back(u01());  // one uniform draw between the normal pairs
    double u, v, s;
    do {
      u = 2.0 * u01() - 1.0;
      v = 2.0 * u01() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    expected.push_back(1 + 2 * u * f);
    expected.push_back(1 + 2 * v * f);
  }
  Rng rng(2718);
  for (std::size_t i = 0; i < expected.size(); i += 3) {
    EXPECT_EQ(rng.uniform01(), expected[i]) << i;
    EXPECT_EQ(rng.normal(1, 2), expected[i + 1]) << i;
    EXPECT_EQ(rng.normal(1, 2), expected[i + 2]) << i;
  }
}

TEST(Rng, SameSeedSameStream) {
  Rng a(12345), b(12345);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(a.uniform01(), b.uniform01());
    ASSERT_EQ(a.normal(0, 1), b.normal(0, 1));
  }
}

TEST(Rng, DifferentSeedsDifferentStreams) {
  Rng a(1), b(2);
  int same = 0;
  for (int i = 0; i < 100; ++i) same += a.next() == b.next() ? 1 : 0;
  EXPECT_EQ(same, 0);
}

TEST(Rng, ReseedRestartsTheStreamAndDropsTheSpareNormal) {
  Rng a(9);
  std::vector<double> first;
  for (int i = 0; i < 5; ++i) first.push_back(a.normal(0, 1));  // odd count: a spare is pending
  a.reseed(9);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(a.normal(0, 1), first[static_cast<std::size_t>(i)]) << i;
}

TEST(Rng, Uniform01IsInTheHalfOpenUnitIntervalWithTheRightMean) {
  // n = 10^6 draws: the mean of U(0,1) has standard error sqrt(1/12/n) = 2.9e-4; we allow
  // 5 standard errors (1.44e-3). The sample variance (1/12) has standard error
  // sqrt((mu4 - sigma^4)/n) = sqrt((1/80 - 1/144)/n) = 7.5e-5: we allow 5 of them (3.7e-4).
  Rng rng(2024);
  const int n = 1000000;
  double sum = 0, sum2 = 0, lo = 1, hi = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(var, 1.0 / 12, 5 * std::sqrt((1.0 / 80 - 1.0 / 144) / n));
  EXPECT_LT(lo, 1e-4);
  EXPECT_GT(hi, 1 - 1e-4);
}

TEST(Rng, UniformIsInItsInterval) {
  Rng rng(77);
  for (int i = 0; i < 100000; ++i) {
    const double v = rng.uniform(-2, 3);
    ASSERT_GE(v, -2.0);
    ASSERT_LT(v, 3.0);
  }
}

TEST(Rng, NormalHasTheRequestedMeanAndVariance) {
  // n = 10^6 draws of N(m = 3, s = 2): the sample mean has standard error s/sqrt(n) = 2e-3
  // and the sample variance s^2 sqrt(2/n) = 5.7e-3. Tolerance: 5 standard errors each,
  // i.e. |mean - 3| < 0.01 and |variance - 4| < 0.0283. The fraction within one sigma must
  // be 0.6827 within 5 * sqrt(p(1-p)/n) = 2.3e-3.
  Rng rng(99);
  const int n = 1000000;
  const double m = 3, s = 2;
  double sum = 0, sum2 = 0;
  int within = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal(m, s);
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sum2 += x * x;
    within += std::abs(x - m) < s ? 1 : 0;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, m, 5 * s / std::sqrt(double(n)));
  EXPECT_NEAR(var, s * s, 5 * s * s * std::sqrt(2.0 / n));
  EXPECT_NEAR(double(within) / n, 0.682689492, 5 * std::sqrt(0.6827 * 0.3173 / n));
}

TEST(Rng, RestoredStateContinuesTheStream) {
  // With a normal deviate's spare pending too: the restored stream must give it next.
  Rng a(5);
  for (int i = 0; i < 7; ++i) a.next();
  (void)a.normal(0, 1);
  const Rng::State saved = a.state();
  std::vector<double> expected;
  for (int i = 0; i < 5; ++i) expected.push_back(a.normal(0, 1) + a.uniform01());
  Rng b(123);
  b.setState(saved);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(b.normal(0, 1) + b.uniform01(), expected[static_cast<std::size_t>(i)]);
  EXPECT_TRUE(saved.haveSpare);
}

}  // namespace
}  // namespace sudodem

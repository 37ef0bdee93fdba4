// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "sudodem/Types.hpp"

namespace sudodem::fastmath {

// The support function of a superquadric needs two real powers per q-norm, and the
// contact search evaluates it millions of times per second: libm's pow (correctly rounded,
// with every special case) was half of the run time. These table-driven log and exp are
// accurate to a few units in the last place (relative error below 1e-15 for |y ln x| < 40,
// growing as 1e-16 |y ln x| beyond), which is far below what the contact geometry resolves,
// and they take the arguments the support function produces: x > 0 finite.

namespace detail {

inline constexpr int kLogBits = 9;  ///< table of 2^9 + 1 nodes on the mantissa in [1, 2]
inline constexpr int kExpBits = 7;  ///< 2^(j / 128), j = 0 .. 127

struct Tables {
  std::array<Real, (1 << kLogBits) + 1> inv{};   ///< a double near 1 / (1 + i / 512)
  std::array<Real, (1 << kLogBits) + 1> logc{};  ///< -ln(inv[i]): ln(m) = ln(m inv) + logc
  std::array<Real, 1 << kExpBits> exp2j{};       ///< 2^(j / 128)
  Tables() {
    for (int i = 0; i <= (1 << kLogBits); ++i) {
      inv[static_cast<std::size_t>(i)] = 1.0 / (1.0 + static_cast<Real>(i) / (1 << kLogBits));
      logc[static_cast<std::size_t>(i)] = -std::log(inv[static_cast<std::size_t>(i)]);
    }
    for (int j = 0; j < (1 << kExpBits); ++j)
      exp2j[static_cast<std::size_t>(j)] = std::exp2(static_cast<Real>(j) / (1 << kExpBits));
  }
};

// Built once at load time; a namespace-scope object has no guard check on each access.
inline const Tables kTables;

inline const Tables& tables() { return kTables; }

// ln 2 split so that k * kLn2Hi is exact for |k| < 2^20 (fdlibm's split).
inline constexpr Real kLn2Hi = 6.93147180369123816490e-01;
inline constexpr Real kLn2Lo = 1.90821492927058770002e-10;

}  // namespace detail

/// Natural logarithm of a positive finite x.
inline Real log(Real x) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  if (biased == 0 || biased == 0x7ff) return std::log(x);  // subnormal, zero, inf, NaN
  const int e = biased - 1023;
  const Real m = std::bit_cast<Real>((bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);  // [1, 2)
  // Nearest node: the top mantissa bits, rounded.
  const auto i =
      static_cast<std::size_t>(((bits >> (52 - detail::kLogBits - 1)) & ((2u << detail::kLogBits) - 1)) + 1) >> 1;
  const auto& T = detail::tables();
  const Real r = m * T.inv[i] - 1;  // |r| < 2^-10 (one rounding, relative to 1: 1.1e-16)
  // ln(1 + r) by its series to r^5 (truncation below 2e-19), in two halves for latency.
  const Real r2 = r * r;
  const Real p = (r - 0.5 * r2) + r2 * r * ((1.0 / 3 - 0.25 * r) + 0.2 * r2);
  return (static_cast<Real>(e) * detail::kLn2Hi + T.logc[i]) + (p + static_cast<Real>(e) * detail::kLn2Lo);
}

/// e^z; underflows to the libm value below -708, overflows to infinity above 709.
inline Real exp(Real z) {
  if (!(z > -708 && z < 709)) return std::exp(z);
  constexpr Real kInvStep = (1 << detail::kExpBits) / 0.69314718055994530942;
  // Round to nearest by the 1.5 * 2^52 shift (no libm call; exact for |z kInvStep| < 2^51).
  constexpr Real kShift = 6755399441055744.0;
  const Real kr = (z * kInvStep + kShift) - kShift;
  const auto k = static_cast<long long>(kr);
  constexpr Real kStepHi = detail::kLn2Hi / (1 << detail::kExpBits);
  constexpr Real kStepLo = detail::kLn2Lo / (1 << detail::kExpBits);
  const Real r = (z - kr * kStepHi) - kr * kStepLo;  // |r| <= ln2 / 256 + rounding
  // e^r by its series to r^5 (truncation below 1e-18), in two halves for latency.
  const Real r2 = r * r;
  const Real p = (1 + r) + r2 * ((0.5 + r * (1.0 / 6)) + r2 * (1.0 / 24 + r * (1.0 / 120)));
  const long long j = k & ((1 << detail::kExpBits) - 1);
  const long long twoPow = (k - j) / (1 << detail::kExpBits);  // exact: k - j is a multiple of 128
  const Real scale = std::bit_cast<Real>(static_cast<std::uint64_t>(twoPow + 1023) << 52);
  return detail::tables().exp2j[static_cast<std::size_t>(j)] * p * scale;
}

/// x^y for positive finite x (x = 0 gives 0 for y > 0, as pow does).
inline Real pow(Real x, Real y) {
  if (!(x > 0)) return std::pow(x, y);
  return fastmath::exp(y * fastmath::log(x));
}

}  // namespace sudodem::fastmath

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace sudodem {

/// Open-addressing hash map from a body-pair key to a contact's position, for the contact
/// container. A broad-phase run looks up every candidate pair and rebuilds the index after
/// erasing: with std::unordered_map that meant one heap node per contact and a pointer
/// chase per lookup, most of a run of a dense pour. Here keys and values sit in two flat
/// arrays (linear probing, at most 70 % full), a rebuild is a fill and a pass of inserts.
/// No erase: the container rebuilds the index when contacts go.
class PairIndex {
 public:
  static constexpr std::uint32_t kAbsent = 0xffffffffu;

  std::size_t size() const { return size_; }
  std::size_t slots() const { return keys_.size(); }
  std::size_t bytes() const {
    return keys_.capacity() * sizeof(std::uint64_t) + values_.capacity() * sizeof(std::uint32_t);
  }

  /// The value stored for key, or kAbsent.
  std::uint32_t find(std::uint64_t key) const {
    if (size_ == 0) return kAbsent;
    for (std::size_t s = slot(key);; s = (s + 1) & mask_) {
      const std::uint64_t k = keys_[s];
      if (k == key) return values_[s];
      if (k == kEmpty) return kAbsent;
    }
  }

  /// Stores (key, value) unless key is present; returns the stored value and whether it
  /// was added.
  std::pair<std::uint32_t, bool> tryEmplace(std::uint64_t key, std::uint32_t value) {
    if (10 * (size_ + 1) > 7 * keys_.size()) grow(size_ + 1);
    for (std::size_t s = slot(key);; s = (s + 1) & mask_) {
      const std::uint64_t k = keys_[s];
      if (k == key) return {values_[s], false};
      if (k == kEmpty) {
        keys_[s] = key;
        values_[s] = value;
        ++size_;
        return {value, true};
      }
    }
  }

  /// Replaces the contents by the n distinct keys keyOf(0 .. n-1), key i with value i (a
  /// rebuild). The slots are random, so each is prefetched a few keys ahead: the table of a
  /// large scene does not fit the cache, and a rebuild was a cache miss per key.
  template <class KeyOf>
  void assign(std::size_t n, KeyOf keyOf) {
    clear(n);
    constexpr std::size_t kAhead = 16;
    for (std::size_t i = 0; i < n; ++i) {
#if defined(__GNUC__)
      if (i + kAhead < n) {
        const std::size_t s = slot(keyOf(i + kAhead));
        __builtin_prefetch(&keys_[s], 1);
        __builtin_prefetch(&values_[s], 1);
      }
#endif
      tryEmplace(keyOf(i), static_cast<std::uint32_t>(i));
    }
  }

  /// Empties the index, keeping room for n keys.
  void clear(std::size_t n = 0) {
    const std::size_t want = capacityFor(n);
    if (want != keys_.size()) {
      keys_.assign(want, kEmpty);
      values_.assign(want, 0);
    } else {
      std::fill(keys_.begin(), keys_.end(), kEmpty);
    }
    mask_ = keys_.size() - 1;
    size_ = 0;
  }

 private:
  // Body ids are non-negative 32-bit integers, so no pair key has all bits set.
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  static std::size_t capacityFor(std::size_t n) {
    std::size_t c = 16;
    while (7 * c < 10 * n) c *= 2;
    return c;
  }
  std::size_t slot(std::uint64_t key) const {
    // The finaliser of splitmix64: neighbouring pairs spread over the table.
    key ^= key >> 30;
    key *= 0xbf58476d1ce4e5b9ull;
    key ^= key >> 27;
    key *= 0x94d049bb133111ebull;
    key ^= key >> 31;
    return static_cast<std::size_t>(key) & mask_;
  }
  void grow(std::size_t n) {
    std::vector<std::uint64_t> keys = std::move(keys_);
    std::vector<std::uint32_t> values = std::move(values_);
    // Doubling: a full table grows to 35 % full.
    keys_.assign(std::max(capacityFor(n), 2 * keys.size()), kEmpty);
    values_.assign(keys_.size(), 0);
    mask_ = keys_.size() - 1;
    size_ = 0;
    for (std::size_t s = 0; s < keys.size(); ++s) {
      if (keys[s] != kEmpty) tryEmplace(keys[s], values[s]);
    }
  }

  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> values_;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
};

}  // namespace sudodem

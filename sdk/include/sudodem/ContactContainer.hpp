// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "sudodem/Contact.hpp"
#include "sudodem/PairIndex.hpp"

namespace sudodem {

/// Flat storage of contacts with O(1) lookup by body pair. The order of contacts depends
/// only on the order of insertions and erasures (both serial), never on the thread count.
/// A contact's bodies are not changed in place (erase it and insert the new pair): the
/// kernel's force gather keeps a layout per contact list, valid while version() is unchanged.
class ContactContainer {
 public:
  static std::uint64_t key(BodyId a, BodyId b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
  }

  std::size_t size() const { return contacts_.size(); }
  bool empty() const { return contacts_.empty(); }
  /// Contact records allocated (sudodem-run --timing's memory report).
  std::size_t capacity() const { return contacts_.capacity(); }
  /// Bytes of the pair index (its two flat arrays).
  std::size_t indexBytes() const { return index_.bytes(); }
  Contact& operator[](std::size_t i) { return contacts_[i]; }
  const Contact& operator[](std::size_t i) const { return contacts_[i]; }
  auto begin() { return contacts_.begin(); }
  auto end() { return contacts_.end(); }
  auto begin() const { return contacts_.begin(); }
  auto end() const { return contacts_.end(); }

  Contact* find(BodyId a, BodyId b) {
    const std::uint32_t i = index_.find(key(a, b));
    return i == PairIndex::kAbsent ? nullptr : &contacts_[i];
  }
  const Contact* find(BodyId a, BodyId b) const {
    const std::uint32_t i = index_.find(key(a, b));
    return i == PairIndex::kAbsent ? nullptr : &contacts_[i];
  }
  bool contains(BodyId a, BodyId b) const { return index_.find(key(a, b)) != PairIndex::kAbsent; }
  /// Changes whenever a contact is added or removed or the order changes.
  std::uint64_t version() const { return version_; }

  /// Adds a potential contact unless the pair is already present; returns whether it was added.
  bool insert(BodyId a, BodyId b) {
    if (!index_.tryEmplace(key(a, b), static_cast<std::uint32_t>(contacts_.size())).second) return false;
    Contact c;
    c.id1 = std::min(a, b);
    c.id2 = std::max(a, b);
    contacts_.push_back(std::move(c));
    ++version_;
    return true;
  }

  /// Removes every contact for which pred(contact) holds; the survivors keep their order.
  template <class Pred>
  std::size_t eraseIf(Pred pred) {
    std::size_t out = 0;
    const std::size_t n = contacts_.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (pred(contacts_[i])) continue;
      if (out != i) contacts_[out] = std::move(contacts_[i]);
      ++out;
    }
    const std::size_t removed = n - out;
    if (removed != 0) {
      contacts_.resize(out);
      rebuildIndex();
      ++version_;
    }
    return removed;
  }

  /// Puts the contacts in (id1, id2) order. A pass over the contacts then walks the bodies
  /// in id order, each body's state fetched near its neighbours' (generators number bodies
  /// in space), and threads that take the contacts in ranges touch mostly bodies of their
  /// own range, which the integrator's ranges also give them. The order then depends only on
  /// the set of pairs, not on when each was found. eraseIf keeps the order and insert
  /// appends: the unsorted tail is sorted and merged in.
  void sortByBodies() {
    if (!sortContacts()) return;
    rebuildIndex();
    ++version_;
  }

  /// One broad-phase run's update in one pass: `keys` are the pairs the run found, as
  /// key(a, b), ascending and distinct. Afterwards the container holds, in (id1, id2) order,
  /// every contact whose pair is listed, a new potential contact for every listed pair it
  /// lacked, and the unlisted contacts for which keepUnlisted(contact) holds (a collider
  /// keeps the real ones). That is eraseIf, insert and sortByBodies in one, with one index
  /// rebuild instead of two and no lookup per pair: both lists are in key order, so they
  /// are merged. The contacts are unsorted only if something appended since the last
  /// sortByBodies; they are sorted first then. Returns the number of contacts added.
  template <class Keep>
  std::size_t mergePairs(std::span<const std::uint64_t> keys, Keep keepUnlisted) {
    bool changed = sortContacts();
    // Forward: drop the unlisted contacts not kept (the survivors keep their order) and
    // count the listed pairs that are new.
    const std::size_t n = contacts_.size(), m = keys.size();
    std::size_t out = 0, p = 0, fresh = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t k = key(contacts_[i].id1, contacts_[i].id2);
      while (p < m && keys[p] < k) {
        ++fresh;
        ++p;
      }
      const bool listed = p < m && keys[p] == k;
      if (listed) ++p;
      if (!listed && !keepUnlisted(static_cast<const Contact&>(contacts_[i]))) continue;
      if (out != i) contacts_[out] = std::move(contacts_[i]);
      ++out;
    }
    fresh += m - p;
    if (out != n) changed = true;
    // Backward: the new pairs merged in, each survivor moved at most once, to its place.
    if (fresh != 0) {
      contacts_.resize(out + fresh);
      std::size_t w = out + fresh, i = out;
      for (std::size_t q = m; q-- > 0 && w != i;) {
        const std::uint64_t kq = keys[q];
        while (i > 0 && key(contacts_[i - 1].id1, contacts_[i - 1].id2) > kq)
          contacts_[--w] = std::move(contacts_[--i]);
        if (i > 0 && key(contacts_[i - 1].id1, contacts_[i - 1].id2) == kq) {
          contacts_[--w] = std::move(contacts_[--i]);
          continue;
        }
        Contact c;
        c.id1 = static_cast<BodyId>(kq >> 32);
        c.id2 = static_cast<BodyId>(kq & 0xffffffffu);
        contacts_[--w] = std::move(c);
      }
      changed = true;
    } else {
      contacts_.resize(out);
    }
    if (changed) {
      rebuildIndex();
      ++version_;
    }
    return fresh;
  }

  /// After BodyStore::removeIf: drops the contacts of removed bodies (newId -1) and
  /// renumbers the others; the survivors keep their order.
  void renumber(const std::vector<BodyId>& newId) {
    auto gone = [&](BodyId id) {
      return id < 0 || static_cast<std::size_t>(id) >= newId.size() || newId[static_cast<std::size_t>(id)] < 0;
    };
    eraseIf([&](const Contact& c) { return gone(c.id1) || gone(c.id2); });
    for (auto& c : contacts_) {
      c.id1 = newId[static_cast<std::size_t>(c.id1)];
      c.id2 = newId[static_cast<std::size_t>(c.id2)];
    }
    rebuildIndex();
    ++version_;
  }

  void clear() {
    contacts_.clear();
    index_.clear();
    ++version_;
  }

 private:
  /// Sorts the contacts by key; returns whether the order changed.
  bool sortContacts() {
    auto less = [](const Contact& a, const Contact& b) { return key(a.id1, a.id2) < key(b.id1, b.id2); };
    const auto mid = std::is_sorted_until(contacts_.begin(), contacts_.end(), less);
    if (mid == contacts_.end()) return false;
    std::sort(mid, contacts_.end(), less);
    std::inplace_merge(contacts_.begin(), mid, contacts_.end(), less);
    return true;
  }
  void rebuildIndex() {
    index_.assign(contacts_.size(), [this](std::size_t i) { return key(contacts_[i].id1, contacts_[i].id2); });
  }
  std::vector<Contact> contacts_;
  PairIndex index_;
  std::uint64_t version_ = 0;
};

}  // namespace sudodem

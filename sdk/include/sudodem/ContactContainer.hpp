// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <cstdint>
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
    auto less = [](const Contact& a, const Contact& b) { return key(a.id1, a.id2) < key(b.id1, b.id2); };
    const auto mid = std::is_sorted_until(contacts_.begin(), contacts_.end(), less);
    if (mid == contacts_.end()) return;
    std::sort(mid, contacts_.end(), less);
    std::inplace_merge(contacts_.begin(), mid, contacts_.end(), less);
    rebuildIndex();
    ++version_;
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
  void rebuildIndex() {
    index_.clear(contacts_.size());
    for (std::uint32_t i = 0; i < contacts_.size(); ++i) index_.tryEmplace(key(contacts_[i].id1, contacts_[i].id2), i);
  }
  std::vector<Contact> contacts_;
  PairIndex index_;
  std::uint64_t version_ = 0;
};

}  // namespace sudodem

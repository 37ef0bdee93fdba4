// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "sudodem/ContactContainer.hpp"

namespace sudodem {
namespace {

std::vector<std::pair<BodyId, BodyId>> pairsOf(const ContactContainer& cc) {
  std::vector<std::pair<BodyId, BodyId>> out;
  for (const auto& c : cc) out.emplace_back(c.id1, c.id2);
  return out;
}

TEST(ContactContainer, KeyIsSymmetric) {
  EXPECT_EQ(ContactContainer::key(3, 7), ContactContainer::key(7, 3));
  EXPECT_NE(ContactContainer::key(3, 7), ContactContainer::key(3, 8));
  EXPECT_NE(ContactContainer::key(0, 1), ContactContainer::key(1, 1));
  // Large ids do not collide through the packing.
  EXPECT_NE(ContactContainer::key(1, 0x7fffffff), ContactContainer::key(0x7fffffff, 0x7fffffff));
}

TEST(ContactContainer, InsertAndFind) {
  ContactContainer cc;
  EXPECT_TRUE(cc.empty());
  EXPECT_TRUE(cc.insert(5, 2));
  EXPECT_TRUE(cc.insert(0, 1));
  EXPECT_FALSE(cc.insert(2, 5)) << "the same pair in the other order is the same contact";
  EXPECT_FALSE(cc.insert(5, 2));
  EXPECT_EQ(cc.size(), 2u);
  // Stored with the smaller id first, in insertion order.
  EXPECT_EQ(pairsOf(cc), (std::vector<std::pair<BodyId, BodyId>>{{2, 5}, {0, 1}}));

  Contact* c = cc.find(5, 2);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c, cc.find(2, 5));
  EXPECT_EQ(c, &cc[0]);
  EXPECT_TRUE(cc.contains(1, 0));
  EXPECT_FALSE(cc.contains(1, 2));
  EXPECT_EQ(cc.find(1, 2), nullptr);
  const ContactContainer& ccc = cc;
  EXPECT_EQ(ccc.find(0, 1), &ccc[1]);
  EXPECT_FALSE(c->isReal());
}

TEST(ContactContainer, EraseIfKeepsOrderAndIndex) {
  ContactContainer cc;
  for (BodyId i = 0; i < 10; ++i) cc.insert(i, i + 100);
  // Mark some contacts so the index can be checked to point at the right object.
  for (auto& c : cc) c.iterMadeReal = c.id1;
  const auto removed = cc.eraseIf([](const Contact& c) { return c.id1 % 3 == 0; });
  EXPECT_EQ(removed, 4u);  // 0, 3, 6, 9
  EXPECT_EQ(pairsOf(cc),
            (std::vector<std::pair<BodyId, BodyId>>{{1, 101}, {2, 102}, {4, 104}, {5, 105}, {7, 107}, {8, 108}}));
  for (BodyId i = 0; i < 10; ++i) {
    Contact* c = cc.find(i + 100, i);
    if (i % 3 == 0) {
      EXPECT_EQ(c, nullptr) << i;
      EXPECT_FALSE(cc.contains(i, i + 100));
    } else {
      ASSERT_NE(c, nullptr) << i;
      EXPECT_EQ(c->id1, i);
      EXPECT_EQ(c->iterMadeReal, i);
    }
  }
  // An erased pair may come back (at the end), and survivors are still found.
  EXPECT_TRUE(cc.insert(3, 103));
  EXPECT_EQ(cc[cc.size() - 1].id1, 3);
  EXPECT_EQ(cc.find(103, 3), &cc[cc.size() - 1]);
  const Contact* c8 = cc.find(8, 108);
  ASSERT_NE(c8, nullptr);
  EXPECT_EQ(c8->iterMadeReal, 8);
  EXPECT_FALSE(cc.insert(8, 108));
}

TEST(ContactContainer, SortByBodiesMergesTheNewPairsIn) {
  ContactContainer cc;
  for (BodyId i : {4, 1, 7, 2}) cc.insert(i, i + 10);
  cc.sortByBodies();
  EXPECT_EQ(pairsOf(cc), (std::vector<std::pair<BodyId, BodyId>>{{1, 11}, {2, 12}, {4, 14}, {7, 17}}));
  for (auto& c : cc) c.iterMadeReal = c.id1;  // follows its contact through the moves
  const auto before = cc.version();
  cc.sortByBodies();  // in order already: nothing changes
  EXPECT_EQ(cc.version(), before);
  cc.insert(3, 0);
  cc.insert(7, 8);
  cc.insert(2, 20);
  EXPECT_NE(cc.version(), before);
  cc.sortByBodies();
  EXPECT_EQ(pairsOf(cc),
            (std::vector<std::pair<BodyId, BodyId>>{{0, 3}, {1, 11}, {2, 12}, {2, 20}, {4, 14}, {7, 8}, {7, 17}}));
  for (const auto& c : cc) {
    EXPECT_EQ(cc.find(c.id2, c.id1), &c);
    if (c.id2 == c.id1 + 10) {
      EXPECT_EQ(c.iterMadeReal, c.id1);
    }
  }
}

// mergePairs is eraseIf (unlisted and not kept), insert (listed and new) and sortByBodies in
// one: checked against those three on random lists, with the contacts' state following them.
TEST(ContactContainer, MergePairsIsEraseInsertAndSortInOne) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<BodyId> id(0, 40);
  for (int round = 0; round < 200; ++round) {
    ContactContainer merged, reference;
    auto fill = [&](ContactContainer& cc, std::mt19937 r) {
      std::uniform_int_distribution<BodyId> u(0, 40);
      for (int k = 0; k < 120; ++k) cc.insert(u(r), u(r));
      if (round % 3 != 0) cc.sortByBodies();                     // else left unsorted, as after a plain insert
      for (auto& c : cc) c.iterMadeReal = 1000 * c.id1 + c.id2;  // "real": kept when unlisted
      std::size_t k = 0;
      for (auto& c : cc) {
        if (k++ % 2 == 0) c.iterMadeReal = -1;
      }
    };
    fill(merged, rng);
    fill(reference, rng);
    rng.discard(240);
    std::set<std::uint64_t> listed;
    const int m = round % 5 == 0 ? 0 : 150;
    for (int k = 0; k < m; ++k) {
      const BodyId a = id(rng), b = id(rng);
      if (a != b) listed.insert(ContactContainer::key(a, b));
    }
    const std::vector<std::uint64_t> keys(listed.begin(), listed.end());
    auto keep = [](const Contact& c) { return c.iterMadeReal >= 0; };

    reference.eraseIf([&](const Contact& c) { return !listed.count(ContactContainer::key(c.id1, c.id2)) && !keep(c); });
    std::size_t added = 0;
    for (const std::uint64_t k : keys) {
      added += reference.insert(static_cast<BodyId>(k >> 32), static_cast<BodyId>(k & 0xffffffffu)) ? 1 : 0;
    }
    reference.sortByBodies();
    const auto before = merged.version();
    EXPECT_EQ(merged.mergePairs(keys, keep), added) << round;
    ASSERT_EQ(pairsOf(merged), pairsOf(reference)) << round;
    for (std::size_t k = 0; k < merged.size(); ++k) {
      EXPECT_EQ(merged[k].iterMadeReal, reference[k].iterMadeReal) << round << " " << k;
      EXPECT_EQ(merged.find(merged[k].id2, merged[k].id1), &merged[k]);
    }
    EXPECT_EQ(merged.find(41, 42), nullptr);
    // Merging the same list again changes nothing.
    const auto after = merged.version();
    if (added != 0) {
      EXPECT_NE(after, before);
    }
    std::vector<std::uint64_t> all;
    for (const auto& c : merged) all.push_back(ContactContainer::key(c.id1, c.id2));
    EXPECT_EQ(merged.mergePairs(all, [](const Contact&) { return false; }), 0u);
    EXPECT_EQ(merged.version(), after);
  }
}

TEST(ContactContainer, VersionChangesWithTheList) {
  ContactContainer cc;
  auto v = cc.version();
  auto changed = [&] {
    const bool c = cc.version() != v;
    v = cc.version();
    return c;
  };
  cc.insert(0, 1);
  EXPECT_TRUE(changed());
  cc.insert(1, 0);  // already there
  EXPECT_FALSE(changed());
  cc.eraseIf([](const Contact&) { return false; });
  EXPECT_FALSE(changed());
  cc.insert(2, 3);
  EXPECT_TRUE(changed());
  cc.eraseIf([](const Contact& c) { return c.id1 == 0; });
  EXPECT_TRUE(changed());
  cc.renumber({-1, -1, 0, 1});
  EXPECT_TRUE(changed());
  cc.clear();
  EXPECT_TRUE(changed());
}

TEST(ContactContainer, EraseIfNothingOrEverything) {
  ContactContainer cc;
  cc.insert(1, 2);
  cc.insert(3, 4);
  EXPECT_EQ(cc.eraseIf([](const Contact&) { return false; }), 0u);
  EXPECT_EQ(cc.size(), 2u);
  EXPECT_NE(cc.find(4, 3), nullptr);
  EXPECT_EQ(cc.eraseIf([](const Contact&) { return true; }), 2u);
  EXPECT_TRUE(cc.empty());
  EXPECT_EQ(cc.find(1, 2), nullptr);
  EXPECT_TRUE(cc.insert(2, 1));
}

TEST(ContactContainer, Clear) {
  ContactContainer cc;
  cc.insert(1, 2);
  cc.clear();
  EXPECT_TRUE(cc.empty());
  EXPECT_FALSE(cc.contains(1, 2));
  EXPECT_TRUE(cc.insert(1, 2));
}

TEST(ContactContainer, ResetDropsHistory) {
  Contact c;
  c.geom = std::make_unique<IGeom>();
  c.phys = std::make_unique<IPhys>();
  c.iterMadeReal = 4;
  EXPECT_TRUE(c.isReal());
  EXPECT_TRUE(c.isFresh(4));
  EXPECT_FALSE(c.isFresh(5));
  c.reset();
  EXPECT_FALSE(c.isReal());
  EXPECT_EQ(c.iterMadeReal, -1);
  EXPECT_EQ(c.geom, nullptr);
  EXPECT_EQ(c.phys, nullptr);
}

}  // namespace
}  // namespace sudodem

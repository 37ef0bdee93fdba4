// SPDX-License-Identifier: GPL-3.0-or-later
// The contact container's flat pair index against std::map, through growth and rebuilds.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <random>

#include "sudodem/ContactContainer.hpp"
#include "sudodem/PairIndex.hpp"

namespace sudodem {
namespace {

TEST(PairIndex, AgreesWithAnOrderedMapThroughGrowthAndRebuilds) {
  std::mt19937_64 rng(4);
  std::uniform_int_distribution<BodyId> id(0, 3000);
  PairIndex index;
  std::map<std::uint64_t, std::uint32_t> ref;
  for (int round = 0; round < 3; ++round) {
    for (int i = 0; i < 40000; ++i) {
      const std::uint64_t k = ContactContainer::key(id(rng), id(rng));
      const auto v = static_cast<std::uint32_t>(ref.size());
      const auto [it, added] = ref.try_emplace(k, v);
      const auto [got, gotAdded] = index.tryEmplace(k, v);
      ASSERT_EQ(gotAdded, added);
      ASSERT_EQ(got, it->second);
    }
    EXPECT_EQ(index.size(), ref.size());
    EXPECT_LE(10 * index.size(), 7 * index.slots());  // at most 70 % full
    for (const auto& [k, v] : ref) ASSERT_EQ(index.find(k), v);
    for (int i = 0; i < 1000; ++i) {
      const std::uint64_t k = ContactContainer::key(id(rng) + 5000, id(rng));
      EXPECT_EQ(index.find(k), PairIndex::kAbsent);
    }
    // A rebuild as after an erasure: keep every other key, renumbered.
    std::map<std::uint64_t, std::uint32_t> kept;
    for (const auto& [k, v] : ref) {
      if (v % 2 == 0) kept.emplace(k, static_cast<std::uint32_t>(kept.size()));
    }
    index.clear(kept.size());
    EXPECT_EQ(index.size(), 0u);
    for (const auto& [k, v] : ref) ASSERT_EQ(index.find(k), PairIndex::kAbsent);
    for (const auto& [k, v] : kept) ASSERT_TRUE(index.tryEmplace(k, v).second);
    for (const auto& [k, v] : kept) ASSERT_EQ(index.find(k), v);
    ref = kept;
  }
  EXPECT_GT(index.bytes(), 0u);
}

TEST(PairIndex, EmptyIndexFindsNothing) {
  PairIndex index;
  EXPECT_EQ(index.find(0), PairIndex::kAbsent);
  EXPECT_EQ(index.size(), 0u);
  index.clear();
  EXPECT_EQ(index.find(ContactContainer::key(1, 2)), PairIndex::kAbsent);
  EXPECT_TRUE(index.tryEmplace(ContactContainer::key(1, 2), 7).second);
  EXPECT_EQ(index.find(ContactContainer::key(2, 1)), 7u);
}

}  // namespace
}  // namespace sudodem

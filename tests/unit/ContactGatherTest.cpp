// SPDX-License-Identifier: GPL-3.0-or-later
// The parallel force gather against the serial pass: every body's force and torque must be
// bit-identical for any number of chunks and threads, with bodies owned by one chunk and
// bodies shared by several, contacts that are not real, and after the contact list changes.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <memory>
#include <vector>

#include "sudodem/Rng.hpp"
#include "sudodem/SphereShape.hpp"
#include "sudodem/kernel/ContactGather.hpp"

namespace sudodem {
namespace {

constexpr int kBodies = 300;

struct GatherScene {
  Scene scene;
  Rng rng{12345};

  GatherScene() {
    for (int i = 0; i < kBodies; ++i) {
      auto s = std::make_shared<SphereShape>();
      s->radius = 1;
      scene.bodies.add(s, 0, Vector3r(i, 0, 0));
    }
  }
  // Pairs mostly between near ids (as after sortByBodies on a generated packing), some far.
  void connect(int count) {
    while (count > 0) {
      const auto a = static_cast<BodyId>(rng.uniform(0, kBodies - 1e-9));
      const bool far = rng.uniform(0, 1) < 0.1;
      const auto b = static_cast<BodyId>(far ? rng.uniform(0, kBodies - 1e-9) : a + 1 + rng.uniform(0, 6));
      if (b == a || b >= kBodies) continue;
      if (scene.contacts.insert(a, b)) --count;
    }
  }
  // Real contacts get forces of mixed magnitudes (so that the order of the additions shows
  // in the last bits); one in four stays potential.
  void setForces() {
    for (auto& c : scene.contacts) {
      c.reset();
      if (rng.uniform(0, 1) < 0.25) continue;
      c.geom = std::make_unique<IGeom>();
      c.phys = std::make_unique<IPhys>();
      auto v = [&] { return Vector3r(rng.uniform(-1, 1) * 1e3, rng.uniform(-1, 1), rng.uniform(-1, 1) * 1e-3); };
      c.phys->force = v();
      c.phys->torque1 = v();
      c.phys->torque2 = v();
    }
  }
  void resetBodies() {
    for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
      scene.bodies.force[i] = Vector3r(0.1, 0, 0);
      scene.bodies.torque[i] = Vector3r::Zero();
    }
  }
  std::vector<Vector3r> serial(bool reversed = false) {
    resetBodies();
    const std::size_t n = scene.contacts.size();
    for (std::size_t j = 0; j < n; ++j) {
      const Contact& c = scene.contacts[reversed ? n - 1 - j : j];
      if (c.isReal()) ContactGather::add(scene, c);
    }
    return snapshot();
  }
  std::vector<Vector3r> gathered(ContactGather& g, int chunks, int threads) {
    resetBodies();
    EXPECT_TRUE(g.prepare(scene, chunks));
#pragma omp parallel num_threads(threads)
    {
      for (int ch = omp_get_thread_num(); ch < chunks; ch += omp_get_num_threads()) {
        for (std::size_t k = g.chunkBegin(ch); k < g.chunkBegin(ch + 1); ++k) g.add(scene, k, scene.contacts[k]);
      }
#pragma omp barrier
      g.addShared(scene);
    }
    return snapshot();
  }
  std::vector<Vector3r> snapshot() const {
    std::vector<Vector3r> out;
    for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
      out.push_back(scene.bodies.force[i]);
      out.push_back(scene.bodies.torque[i]);
    }
    return out;
  }
};

bool sameBits(const std::vector<Vector3r>& a, const std::vector<Vector3r>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vector3r)) == 0;
}

TEST(ContactGather, ParallelSumsAreTheSerialPassBitForBit) {
  GatherScene s;
  s.connect(1200);
  s.scene.contacts.sortByBodies();
  s.setForces();
  const auto reference = s.serial();
  // The test can fail: summing in another order changes some bits.
  EXPECT_FALSE(sameBits(reference, s.serial(true)));
  ContactGather g;
  for (int chunks : {1, 2, 3, 5, 16}) {
    for (int threads : {1, 2, 3}) {
      EXPECT_TRUE(sameBits(reference, s.gathered(g, chunks, threads)))
          << chunks << " chunks, " << threads << " threads";
    }
  }
}

TEST(ContactGather, UnsortedContactsAndChangesOfTheList) {
  GatherScene s;
  s.connect(800);  // insertion order: every body shared by several chunks
  s.setForces();
  ContactGather g;
  EXPECT_TRUE(sameBits(s.serial(), s.gathered(g, 4, 2)));
  // Contacts becoming real or not between steps keep the layout.
  s.setForces();
  EXPECT_TRUE(sameBits(s.serial(), s.gathered(g, 4, 2)));
  // Removed, added and reordered contacts: the layout is made again.
  s.scene.contacts.eraseIf([](const Contact& c) { return (c.id1 + c.id2) % 5 == 0; });
  s.connect(100);
  s.setForces();
  EXPECT_TRUE(sameBits(s.serial(), s.gathered(g, 4, 2)));
  s.scene.contacts.sortByBodies();
  EXPECT_TRUE(sameBits(s.serial(), s.gathered(g, 4, 2)));
  EXPECT_TRUE(sameBits(s.serial(), s.gathered(g, 3, 2)));
}

TEST(ContactGather, BalancedBoundariesMoveAndKeepTheBits) {
  GatherScene s;
  s.connect(1200);
  s.scene.contacts.sortByBodies();
  s.setForces();
  const auto reference = s.serial();
  ContactGather g;
  ASSERT_TRUE(sameBits(reference, s.gathered(g, 3, 2)));
  const std::size_t n = s.scene.contacts.size();
  EXPECT_EQ(g.chunkBegin(1), n / 3);
  EXPECT_EQ(g.chunkBegin(2), 2 * n / 3);
  // Within 3 % of the mean nothing moves; chunk 0 measured four times as slow as the
  // others: both boundaries move back (chunk 0 held two thirds of the cost).
  const double even[3] = {1.0, 1.01, 1.02};
  for (int loop = 0; loop < 8; ++loop) g.balance(even);
  EXPECT_TRUE(sameBits(reference, s.gathered(g, 3, 2)));
  EXPECT_EQ(g.chunkBegin(1), n / 3);
  const double skewed[3] = {4.0, 1.0, 1.0};
  for (int loop = 0; loop < 8; ++loop) g.balance(skewed);
  EXPECT_TRUE(sameBits(reference, s.gathered(g, 3, 2)));
  const std::size_t first = g.chunkBegin(1);
  EXPECT_LT(first, n / 3);
  EXPECT_GT(first, n / 12);  // halfway from n / 3 towards n / 6, where a third of the cost is: n / 4
  EXPECT_LE(g.chunkBegin(1), g.chunkBegin(2));
  EXPECT_EQ(g.chunkBegin(3), n);
  // The moved boundaries stay through a change of the list (as shares of the contacts) and
  // the sums stay bit-identical for every thread count.
  s.connect(60);
  s.scene.contacts.sortByBodies();
  s.setForces();
  const auto changed = s.serial();
  for (int threads : {1, 2, 3}) EXPECT_TRUE(sameBits(changed, s.gathered(g, 3, threads))) << threads;
  EXPECT_LT(g.chunkBegin(1), s.scene.contacts.size() / 3);
}

}  // namespace
}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "Fakes.hpp"
#include "sudodem/Rng.hpp"
#include "sudodem/kernel/SceneEstimate.hpp"

namespace sudodem {
namespace {

using nlohmann::json;

TEST(SceneEstimateTest, ParseSize) {
  EXPECT_EQ(SceneEstimate::parseSize("4G"), std::uint64_t{4} << 30);
  EXPECT_EQ(SceneEstimate::parseSize("512M"), std::uint64_t{512} << 20);
  EXPECT_EQ(SceneEstimate::parseSize("512MiB"), std::uint64_t{512} << 20);
  EXPECT_EQ(SceneEstimate::parseSize("2 gb"), std::uint64_t{2} << 30);
  EXPECT_EQ(SceneEstimate::parseSize("1.5G"), std::uint64_t{3} << 29);
  EXPECT_EQ(SceneEstimate::parseSize("64k"), std::uint64_t{64} << 10);
  EXPECT_EQ(SceneEstimate::parseSize("1T"), std::uint64_t{1} << 40);
  EXPECT_EQ(SceneEstimate::parseSize("100000"), 100000u);
  EXPECT_EQ(SceneEstimate::parseSize("unlimited"), 0u);
  EXPECT_EQ(SceneEstimate::parseSize("0"), 0u);
  for (const char* bad : {"", "G", "lots", "4X", "-1G", "1e3", "4GG", "1.2.3M", "99999999999T"})
    EXPECT_FALSE(SceneEstimate::parseSize(bad)) << bad;
}

TEST(SceneEstimateTest, AvailableMemoryIsPlausible) {
  const auto a = SceneEstimate::availableMemory();
  if (!a) GTEST_SKIP() << "no /proc/meminfo";
  EXPECT_GT(*a, std::uint64_t{1} << 20);
}

TEST(SceneEstimateTest, BodiesCountsListedAndPlannedWithoutBuilding) {
  auto kernel = fakes::fakeKernel();
  json doc = fakes::minimalScene();
  doc["variables"] = {{"N", 1000000000}};
  doc["bodies"] = json::parse(R"([
    {"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [0, 0, 0]},
    {"generate": "FakeLine", "n": 7, "body": {"shape": {"type": "ShapeA", "radius": 0.1}}},
    {"generate": "FakeLine", "n": "2*N", "body": {"shape": {"type": "ShapeA", "radius": 0.1}}},
    {"generate": "FakeLine", "n": 5, "retractOdd": true, "body": {"shape": {"type": "ShapeA", "radius": 0.1}}},
    {"generate": "FakeLine", "n": "nope", "body": {}},
    {"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [1, 0, 0]}
  ])");
  const auto b = SceneEstimate::bodies(doc, kernel->registry());
  // 2 listed, 7 + 2e9 planned; the retracting one cannot tell, the broken one is the loader's to report.
  EXPECT_EQ(b.count, 2000000009u);
  EXPECT_EQ(b.largestPointer, "/bodies/2");
  EXPECT_EQ(b.largestCount, 2000000000u);

  const SceneEstimate::Limit limit{std::uint64_t{1} << 30, "--max-memory 1G"};
  try {
    SceneEstimate::checkBodies(doc, kernel->registry(), "big.json", limit);
    ADD_FAILURE() << "two billion bodies fit in 1 GiB?";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].file, "big.json");
    EXPECT_EQ(e.problems()[0].pointer, "/bodies/2");
    EXPECT_NE(e.problems()[0].message.find("the scene would make 2000000009 bodies (2000000000 from this generator)"),
              std::string::npos)
        << e.problems()[0].message;
  }
  doc["bodies"].erase(2);
  EXPECT_NO_THROW(SceneEstimate::checkBodies(doc, kernel->registry(), "small.json", limit));
  EXPECT_NO_THROW(SceneEstimate::checkBodies(doc, kernel->registry(), "small.json", {}));
}

/// Spheres (fake balls) at random positions with random radii, and a wall.
Scene randomScene(std::size_t n, double box, double rmin, double rmax, std::uint64_t seed) {
  Scene s;
  Rng rng(seed);
  for (std::size_t i = 0; i < n; ++i) {
    auto b = std::make_shared<fakes::FakeBall>();
    b->radius = rng.uniform(rmin, rmax);
    s.bodies.add(b, 0, Vector3r(rng.uniform(0, box), rng.uniform(0, box), rng.uniform(0, box)));
  }
  s.bodies.add(std::make_shared<fakes::FakeWall>(), 0, Vector3r::Zero());
  return s;
}

TEST(SceneEstimateTest, PairsMatchBruteForce) {
  for (const double margin : {0.0, 0.05}) {
    const Scene s = randomScene(600, 2.0, 0.02, 0.15, 11);
    const auto p = SceneEstimate::pairs(s, margin, 1u << 30);
    std::uint64_t overlapping = 0, touching = 0;
    const auto& b = s.bodies;
    for (std::size_t i = 0; i + 1 < b.size(); ++i) {
      for (std::size_t j = i + 1; j + 1 < b.size(); ++j) {  // the wall (last) is not counted
        const double ri = b.shape[i]->boundingRadius(), rj = b.shape[j]->boundingRadius();
        const Vector3r d = (b.pos[j] - b.pos[i]).cwiseAbs();
        const double reach = ri + rj + 2 * margin;
        if ((d.array() < reach).all()) ++overlapping;
        if (d.norm() < ri + rj) ++touching;
      }
    }
    EXPECT_TRUE(p.complete);
    EXPECT_GT(touching, 50u);  // the check has something to find
    EXPECT_EQ(p.overlapping, overlapping) << margin;
    EXPECT_EQ(p.touching, touching) << margin;
  }
}

TEST(SceneEstimateTest, PairsStopAtTheCap) {
  // Every pair of 3000 large spheres in a small box overlaps: 4.5 million pairs.
  const Scene s = randomScene(3000, 0.1, 1.0, 1.0, 3);
  const auto p = SceneEstimate::pairs(s, 0, 10000);
  EXPECT_TRUE(p.capped);
  EXPECT_FALSE(p.complete);
  EXPECT_EQ(p.overlapping, 10001u);
  const auto all = SceneEstimate::pairs(s, 0, 1u << 30);
  EXPECT_EQ(all.overlapping, 3000u * 2999u / 2);
}

}  // namespace
}  // namespace sudodem

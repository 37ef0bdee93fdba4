// SPDX-License-Identifier: GPL-3.0-or-later
// Unit tests of the sweep-and-prune collider on a hand-built scene of boxes.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "CellGrid.hpp"
#include "InsertionSortCollider.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/Registrar.hpp"
#include "sudodem/Scene.hpp"
#include "sudodem/Shape.hpp"

namespace sudodem {
namespace {

constexpr Real kInf = std::numeric_limits<Real>::infinity();

/// A box of half-extents `half` (infinite components make a wall-like slab).
class FakeBox : public Shape {
 public:
  FakeBox(const Vector3r& h, bool asph) : half(h), asph_(asph) { shapeType = 0; }
  Vector3r half;
  Real volume() const override { return 8 * half.prod(); }
  MassProperties massProperties(Real) const override { return {}; }
  bool aspherical() const override { return asph_; }
  Real boundingRadius() const override { return half.allFinite() ? half.norm() : kInf; }

 private:
  bool asph_;
};

/// Exact bounds of a FakeBox: axis-aligned around the centre, or of the rotated box when
/// the body is aspherical.
class FakeBo1 : public Bo1For<FakeBox> {
 public:
  void go(Scene& scene, BodyId id, const FakeBox& box) const override {
    const auto i = static_cast<std::size_t>(id);
    auto& b = scene.bodies;
    Vector3r ext = box.half;
    if (b.aspherical[i] != 0) ext = b.ori[i].toRotationMatrix().cwiseAbs() * box.half;
    b.aabbMin[i] = b.pos[i] - ext;
    b.aabbMax[i] = b.pos[i] + ext;
  }
};

class FakeGeom : public IGeom {};
class FakePhys : public IPhys {};

struct World {
  Scene scene;
  FakeBo1 bo1;
  World() { scene.boundFunctors = {&bo1}; }

  BodyId add(const Vector3r& pos, const Vector3r& half, bool fixed = false, bool aspherical = false) {
    const BodyId id = scene.bodies.add(std::make_shared<FakeBox>(half, aspherical), 0, pos);
    if (fixed) scene.bodies.blockedDOFs[static_cast<std::size_t>(id)] = DOF_ALL;
    ++scene.bodiesVersion;
    return id;
  }
  /// One step as the kernel runs it.
  void step(InsertionSortCollider& c) {
    if (c.isActivated(scene)) c.run(scene);
    ++scene.iter;
  }
  std::set<std::pair<BodyId, BodyId>> pairs() const {
    std::set<std::pair<BodyId, BodyId>> s;
    for (const auto& c : scene.contacts) s.emplace(c.id1, c.id2);
    return s;
  }
  std::vector<std::pair<BodyId, BodyId>> orderedPairs() const {
    std::vector<std::pair<BodyId, BodyId>> v;
    for (const auto& c : scene.contacts) v.emplace_back(c.id1, c.id2);
    return v;
  }
  /// Every pair whose exact boxes (enlarged by `margin`) overlap, except two fixed bodies and
  /// pairs whose bounding spheres, grown by `margin`, are apart.
  std::set<std::pair<BodyId, BodyId>> bruteForce(Real margin) {
    auto& b = scene.bodies;
    for (std::size_t i = 0; i < b.size(); ++i) bo1.invoke(scene, static_cast<BodyId>(i));
    std::set<std::pair<BodyId, BodyId>> s;
    for (std::size_t i = 0; i < b.size(); ++i) {
      for (std::size_t j = i + 1; j < b.size(); ++j) {
        bool ov = true;
        for (int k = 0; k < 3; ++k) {
          if (b.aabbMin[i][k] - margin > b.aabbMax[j][k] + margin ||
              b.aabbMin[j][k] - margin > b.aabbMax[i][k] + margin)
            ov = false;
        }
        // Bodies whose surfaces may each move by margin before the next run cannot touch
        // if their bounding spheres grown by margin do not overlap.
        const Real ri = b.shape[i]->boundingRadius(), rj = b.shape[j]->boundingRadius();
        if (std::isfinite(ri) && std::isfinite(rj) && (b.pos[i] - b.pos[j]).norm() > ri + rj + 2 * margin) ov = false;
        if (ov && !(b.isFixed(static_cast<BodyId>(i)) && b.isFixed(static_cast<BodyId>(j))))
          s.emplace(static_cast<BodyId>(i), static_cast<BodyId>(j));
      }
    }
    return s;
  }
  void makeReal(BodyId a, BodyId b) {
    Contact* c = scene.contacts.find(a, b);
    ASSERT_NE(c, nullptr);
    c->geom = std::make_unique<FakeGeom>();
    c->phys = std::make_unique<FakePhys>();
  }
};

InsertionSortCollider makeCollider(Real verletDist, int sortAxis = 0, const char* method = "auto") {
  nlohmann::json j = {
      {"verletDist", verletDist}, {"sortAxis", sortAxis}, {"method", method}, {"label", "collider"}, {"dead", false}};
  return *make<InsertionSortCollider>(j);
}

/// Random boxes in a 10 m cube plus a floor slab (fixed, infinite in x and y).
void randomScene(World& w, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Real> u(0, 10), h(0.05, 0.4);
  w.add(Vector3r(0, 0, 0), Vector3r(kInf, kInf, 0), true);
  for (int i = 0; i < n; ++i) {
    const bool fixed = (i % 17) == 0;
    const bool asph = (i % 5) == 0;
    w.add(Vector3r(u(rng), u(rng), u(rng)), Vector3r(h(rng), h(rng), h(rng)), fixed, asph);
  }
}

TEST(InsertionSortCollider, SchemaDeclaresParameters) {
  const Schema& s = declarationOf<InsertionSortCollider>().schema();
  for (const char* name : {"label", "dead", "bounders", "verletDist", "sortAxis", "method"}) {
    const ParamSpec* p = s.find(name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_FALSE(p->doc.empty()) << name;
  }
  const ParamSpec* v = s.find("verletDist");
  const ParamSpec* axis = s.find("sortAxis");
  const ParamSpec* bounders = s.find("bounders");
  ASSERT_TRUE(v != nullptr && axis != nullptr && bounders != nullptr);
  EXPECT_EQ(v->units, "m");
  EXPECT_EQ(v->defaultValue.get<double>(), -0.5);
  EXPECT_EQ(axis->defaultValue.get<long long>(), 0);
  EXPECT_TRUE(bounders->componentKind == Kind::BoundFunctor);
}

TEST(InsertionSortCollider, FindsOverlappingPairsAndOnlyThose) {
  for (const char* method : {"sweep", "grid", "auto"}) {
    for (int axis = 0; axis < 3; ++axis) {
      for (Real v : {0.0, 0.05}) {
        World w;
        randomScene(w, 2500, 7);
        auto c = makeCollider(v, axis, method);
        c.setup(w.scene);
        w.step(c);
        EXPECT_EQ(c.numRuns(), 1);
        // The floor slab is left out of the grid and searched by its slab.
        EXPECT_EQ(c.gridRuns(), std::string(method) == "sweep" ? 0 : 1) << method;
        const auto expected = w.bruteForce(v);
        EXPECT_GT(expected.size(), 1000u);
        EXPECT_EQ(w.pairs(), expected) << method << " axis " << axis << " verletDist " << v;
        EXPECT_EQ(w.scene.contacts.size(), expected.size());  // no duplicates
      }
    }
  }
}

/// Bodies of very different sizes, a few of them large (more than four times the median
/// box: left out of the grid), moving for many steps: the cell grid must give the very
/// contacts of the sweep, in the same order (hence the same results downstream).
std::vector<std::vector<std::pair<BodyId, BodyId>>> mixedHistory(const char* method, int threads,
                                                                 long long* gridRuns = nullptr) {
  omp_set_dynamic(0);
  omp_set_num_threads(threads);
  World w;
  randomScene(w, 4000, 21);
  for (int i = 0; i < 6; ++i) w.add(Vector3r(1.5 * i, 5, 5), Vector3r(1.2, 0.2, 2.5), false, i % 2 == 0);
  w.add(Vector3r(0, 0, 10), Vector3r(kInf, kInf, 0), true);  // a lid
  auto col = makeCollider(0.04, 0, method);
  std::mt19937_64 rng(9);
  std::normal_distribution<Real> step(0, 0.03), turn(0, 0.02);
  std::vector<std::vector<std::pair<BodyId, BodyId>>> out;
  for (int it = 0; it < 60; ++it) {
    w.step(col);
    out.push_back(w.orderedPairs());
    // Some potential contacts become real, as the interaction loop does.
    for (std::size_t k = 0; k < w.scene.contacts.size(); k += 7) {
      Contact& c = w.scene.contacts[k];
      if (!c.isReal()) {
        c.geom = std::make_unique<FakeGeom>();
        c.phys = std::make_unique<FakePhys>();
      }
    }
    for (std::size_t i = 0; i < w.scene.bodies.size(); ++i) {
      if (w.scene.bodies.isFixed(static_cast<BodyId>(i))) continue;
      w.scene.bodies.pos[i] += Vector3r(step(rng), step(rng), step(rng));
      if (w.scene.bodies.aspherical[i] != 0) {
        w.scene.bodies.ori[i] =
            (w.scene.bodies.ori[i] * Quaternionr(AngleAxisr(turn(rng), Vector3r::UnitY()))).normalized();
      }
    }
  }
  EXPECT_GT(col.numRuns(), 30);
  if (gridRuns != nullptr) *gridRuns = col.gridRuns();
  return out;
}

TEST(InsertionSortCollider, GridGivesTheSweepsContactsInTheSweepsOrder) {
  const int before = omp_get_max_threads();
  long long sweepGrid = -1, gridGrid = -1, autoGrid = -1;
  const auto sweep = mixedHistory("sweep", 1, &sweepGrid);
  const auto grid = mixedHistory("grid", 1, &gridGrid);
  const auto gridTwo = mixedHistory("grid", 2);
  const auto autoTwo = mixedHistory("auto", 2, &autoGrid);
  omp_set_num_threads(before);
  EXPECT_EQ(sweepGrid, 0);
  EXPECT_EQ(gridGrid, static_cast<long long>(grid.size()));  // every run used the grid
  EXPECT_GT(autoGrid, 0);
  ASSERT_EQ(sweep.size(), grid.size());
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    EXPECT_GT(sweep[i].size(), 1000u);
    EXPECT_EQ(sweep[i], grid[i]) << "step " << i;
    EXPECT_EQ(sweep[i], gridTwo[i]) << "step " << i;
    EXPECT_EQ(sweep[i], autoTwo[i]) << "step " << i;
  }
}

TEST(InsertionSortCollider, GridWithManyLargeBodies) {
  // Large bodies (more than four times the median box) are left out of the bins and tested
  // against the cells their boxes reach; among themselves directly up to 64 of them, along
  // their slab beyond. Both against brute force, with fixed ones among them.
  for (const int numLarge : {20, 90}) {
    World w;
    randomScene(w, 2000, 5);
    std::mt19937_64 rng(static_cast<unsigned>(numLarge));
    std::uniform_real_distribution<Real> u(0, 10), h(1.5, 2.5);
    for (int i = 0; i < numLarge; ++i) {
      w.add(Vector3r(u(rng), u(rng), u(rng)), Vector3r(h(rng), h(rng), h(rng)), i % 3 == 0, i % 4 == 0);
    }
    auto grid = makeCollider(0.05, 0, "grid");
    w.step(grid);
    EXPECT_EQ(grid.gridRuns(), 1);
    const auto expected = w.bruteForce(0.05);
    EXPECT_EQ(w.pairs(), expected) << numLarge;
    EXPECT_EQ(w.scene.contacts.size(), expected.size());
    World v;
    randomScene(v, 2000, 5);
    std::mt19937_64 rng2(static_cast<unsigned>(numLarge));
    for (int i = 0; i < numLarge; ++i) {
      v.add(Vector3r(u(rng2), u(rng2), u(rng2)), Vector3r(h(rng2), h(rng2), h(rng2)), i % 3 == 0, i % 4 == 0);
    }
    auto sweep = makeCollider(0.05, 0, "sweep");
    v.step(sweep);
    EXPECT_EQ(v.orderedPairs(), w.orderedPairs()) << numLarge;
  }
}

TEST(InsertionSortCollider, GridFallsBackToTheSweepWhenBodiesAreSpreadThin) {
  // One body a kilometre away: a grid over the lower corners would need ~1e13 cells.
  World w;
  randomScene(w, 500, 3);
  w.add(Vector3r(1000, 1000, 1000), Vector3r(0.2, 0.2, 0.2));
  auto col = makeCollider(0.05, 0, "grid");
  w.step(col);
  EXPECT_EQ(col.numRuns(), 1);
  EXPECT_EQ(col.gridRuns(), 0);
  EXPECT_EQ(w.pairs(), w.bruteForce(0.05));
}

TEST(CellGrid, OverlappingBinnedBoxesAreNeighbours) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<Real> u(-3, 3), h(0.01, 0.3);
  std::vector<Vector3r> lo, hi;
  for (int i = 0; i < 3000; ++i) {
    const Vector3r c(u(rng), u(rng), 0.1 * u(rng));
    const Vector3r e(h(rng), h(rng), h(rng));
    lo.push_back(c - e);
    hi.push_back(c + e);
  }
  lo.emplace_back(-kInf, -kInf, -1);  // a floor: unbounded, not binned
  hi.emplace_back(kInf, kInf, -1);
  lo.emplace_back(0, 0, 0);  // twenty times the median: not binned
  hi.emplace_back(8, 8, 8);
  CellGrid g;
  ASSERT_TRUE(g.build(lo, hi, 100000));
  const std::size_t n = lo.size();
  EXPECT_FALSE(g.binned(n - 1));
  EXPECT_FALSE(g.binned(n - 2));
  EXPECT_EQ(g.large(), (std::vector<BodyId>{static_cast<BodyId>(n - 2), static_cast<BodyId>(n - 1)}));
  std::size_t overlapping = 0;
  for (std::size_t i = 0; i + 2 < n; ++i) {
    ASSERT_TRUE(g.binned(i));
    std::set<std::size_t> near;
    g.forNeighbours(i, [&](std::size_t j) { EXPECT_TRUE(near.insert(j).second) << "visited twice"; });
    EXPECT_TRUE(near.count(i));
    for (std::size_t j = 0; j + 2 < n; ++j) {
      const bool ov = (lo[i].array() <= hi[j].array()).all() && (lo[j].array() <= hi[i].array()).all();
      if (!ov) continue;
      ++overlapping;
      EXPECT_TRUE(near.count(j)) << i << " " << j;
    }
  }
  EXPECT_GT(overlapping, 6000u);
  // The half-stencil scan yields each overlapping pair of binned boxes exactly once.
  std::set<std::pair<std::size_t, std::size_t>> scanned, expected;
  std::size_t calls = 0;
  g.overlappingPairs(0, g.numCells() / 3, [&](std::size_t i, std::size_t j) {
    ++calls;
    scanned.emplace(std::min(i, j), std::max(i, j));
  });
  g.overlappingPairs(g.numCells() / 3, g.numCells(), [&](std::size_t i, std::size_t j) {
    ++calls;
    scanned.emplace(std::min(i, j), std::max(i, j));
  });
  for (std::size_t i = 0; i + 2 < n; ++i) {
    for (std::size_t j = i + 1; j + 2 < n; ++j) {
      if ((lo[i].array() <= hi[j].array()).all() && (lo[j].array() <= hi[i].array()).all()) expected.emplace(i, j);
    }
  }
  EXPECT_EQ(calls, scanned.size());
  EXPECT_EQ(scanned, expected);
  // The count of pairs looked at is that of the neighbour lists, each pair once.
  double visits = 0;
  for (std::size_t i = 0; i + 2 < n; ++i) g.forNeighbours(i, [&](std::size_t) { visits += 1; });
  EXPECT_DOUBLE_EQ(g.candidatePairs(), 0.5 * visits);
  // Spread thin, the grid refuses.
  lo.emplace_back(1e6, 0, 0);
  hi.emplace_back(1e6 + 0.1, 0.1, 0.1);
  EXPECT_FALSE(g.build(lo, hi, 100000));
}

TEST(InsertionSortCollider, SimpleOverlapAndGap) {
  World w;
  const BodyId a = w.add(Vector3r(0, 0, 0), Vector3r(1, 1, 1));
  const BodyId b = w.add(Vector3r(1.9, 0, 0), Vector3r(1, 1, 1));    // overlaps a
  const BodyId c = w.add(Vector3r(4.5, 0, 0), Vector3r(1, 1, 1));    // 0.6 from b: apart
  const BodyId d = w.add(Vector3r(1.9, 2.5, 0), Vector3r(1, 1, 1));  // overlaps b on x only
  auto col = makeCollider(0.1);
  w.step(col);
  EXPECT_EQ(w.pairs(), (std::set<std::pair<BodyId, BodyId>>{{a, b}}));
  (void)c;
  (void)d;
}

TEST(InsertionSortCollider, SkipsPairsOfTwoFixedBodies) {
  World w;
  const BodyId floor = w.add(Vector3r(0, 0, 0), Vector3r(kInf, kInf, 0), true);
  const BodyId side = w.add(Vector3r(0, 0, 0), Vector3r(0, kInf, kInf), true);  // crosses the floor
  const BodyId f1 = w.add(Vector3r(1, 1, 0.5), Vector3r(1, 1, 1), true);
  const BodyId f2 = w.add(Vector3r(1.5, 1, 0.5), Vector3r(1, 1, 1), true);
  const BodyId free = w.add(Vector3r(1.2, 1, 0.9), Vector3r(1, 1, 1));
  auto col = makeCollider(0.01);
  w.step(col);
  const std::set<std::pair<BodyId, BodyId>> expected{{floor, free}, {f1, free}, {f2, free}};
  EXPECT_EQ(w.pairs(), expected);
  EXPECT_FALSE(w.scene.contacts.contains(floor, side));
  EXPECT_FALSE(w.scene.contacts.contains(f1, f2));
  EXPECT_FALSE(w.scene.contacts.contains(floor, f1));

  // A non-real contact between two fixed bodies (from elsewhere) is dropped at the next run.
  w.scene.contacts.insert(f1, f2);
  w.scene.bodies.pos[static_cast<std::size_t>(free)].x() += 1;  // moved beyond the margin
  w.step(col);
  EXPECT_EQ(col.numRuns(), 2);
  EXPECT_FALSE(w.scene.contacts.contains(f1, f2));
}

TEST(InsertionSortCollider, ErasesSeparatedPotentialContactsButKeepsRealOnes) {
  World w;
  const BodyId a = w.add(Vector3r(0, 0, 0), Vector3r(1, 1, 1));
  const BodyId b = w.add(Vector3r(1.9, 0, 0), Vector3r(1, 1, 1));
  const BodyId c = w.add(Vector3r(0, 5, 0), Vector3r(1, 1, 1));
  const BodyId d = w.add(Vector3r(1.9, 5, 0), Vector3r(1, 1, 1));
  auto col = makeCollider(0.1);
  w.step(col);
  ASSERT_TRUE(w.scene.contacts.contains(a, b));
  ASSERT_TRUE(w.scene.contacts.contains(c, d));
  w.makeReal(c, d);

  // Separate both pairs far beyond the margin.
  w.scene.bodies.pos[static_cast<std::size_t>(b)].x() += 3;
  w.scene.bodies.pos[static_cast<std::size_t>(d)].x() += 3;
  w.step(col);
  EXPECT_EQ(col.numRuns(), 2);
  EXPECT_FALSE(w.scene.contacts.contains(a, b));
  // Real: the law or the Ig2 functor ends it, not the collider.
  Contact* cd = w.scene.contacts.find(c, d);
  ASSERT_NE(cd, nullptr);
  EXPECT_TRUE(cd->isReal());

  // Once no longer real, it goes at the next run.
  cd->reset();
  w.scene.bodies.pos[static_cast<std::size_t>(d)].x() += 3;
  w.step(col);
  EXPECT_EQ(col.numRuns(), 3);
  EXPECT_FALSE(w.scene.contacts.contains(c, d));
  EXPECT_TRUE(w.scene.contacts.empty());
}

TEST(InsertionSortCollider, KeepsPotentialContactWhileEnlargedBoxesOverlap) {
  World w;
  const BodyId a = w.add(Vector3r(0, 0, 0), Vector3r(1, 1, 1));
  const BodyId b = w.add(Vector3r(2.1, 0, 0), Vector3r(1, 1, 1));  // gap 0.1 < 2 x 0.1
  auto col = makeCollider(0.1);
  w.step(col);
  EXPECT_TRUE(w.scene.contacts.contains(a, b));
  w.scene.bodies.pos[static_cast<std::size_t>(a)].x() -= 0.15;  // gap 0.25 > 0.2: boxes apart
  w.step(col);
  EXPECT_EQ(col.numRuns(), 2);
  EXPECT_FALSE(w.scene.contacts.contains(a, b));
}

TEST(InsertionSortCollider, RunsOnlyWhenSomeBodyLeavesItsMargin) {
  World w;
  const BodyId a = w.add(Vector3r(0, 0, 0), Vector3r(1, 1, 1));
  w.add(Vector3r(5, 0, 0), Vector3r(1, 1, 1));
  auto col = makeCollider(0.1);
  col.setup(w.scene);
  w.step(col);
  EXPECT_EQ(col.numRuns(), 1);
  for (int i = 0; i < 5; ++i) w.step(col);
  EXPECT_EQ(col.numRuns(), 1);

  auto& pos = w.scene.bodies.pos[static_cast<std::size_t>(a)];
  pos.y() = 0.06;
  w.step(col);
  EXPECT_EQ(col.numRuns(), 1);
  pos.y() = 0.06;  // 0.0992 away: still inside the margin
  pos.z() = -0.079;
  w.step(col);
  EXPECT_EQ(col.numRuns(), 1);
  pos.z() = -0.0801;  // 0.10006 away (Euclidean): beyond, although no coordinate moved by 0.1
  w.step(col);
  EXPECT_EQ(col.numRuns(), 2);
  w.step(col);
  EXPECT_EQ(col.numRuns(), 2);  // reference positions were updated

  // Adding a body always triggers a run.
  const BodyId c = w.add(Vector3r(0.5, 0, 0), Vector3r(1, 1, 1));
  w.step(col);
  EXPECT_EQ(col.numRuns(), 3);
  EXPECT_TRUE(w.scene.contacts.contains(a, c));

  double runs = 0, v = 0;
  EXPECT_TRUE(col.attribute("numRuns", runs));
  EXPECT_TRUE(col.attribute("verletDist", v));
  EXPECT_FALSE(col.attribute("nonsense", v));
  EXPECT_EQ(runs, 3.0);
  EXPECT_EQ(v, 0.1);
  // The numeric parameters and the declared attributes, in declaration order; verletDist
  // reports the distance in use.
  EXPECT_EQ(col.attributeNames(),
            (std::vector<std::string>{"verletDist", "sortAxis", "numRuns", "gridRuns", "memoryBytes"}));
  // After runs, the arrays hold at least one bound pair per body (sudodem-run --timing).
  double bytes = 0;
  EXPECT_TRUE(col.attribute("memoryBytes", bytes));
  EXPECT_GE(bytes, 2.0 * sizeof(Vector3r));
}

TEST(InsertionSortCollider, ZeroVerletDistRunsEveryStep) {
  World w;
  w.add(Vector3r(0, 0, 0), Vector3r(1, 1, 1));
  auto col = makeCollider(0.0);
  for (int i = 0; i < 4; ++i) w.step(col);
  EXPECT_EQ(col.numRuns(), 4);
}

TEST(InsertionSortCollider, RotationOfAsphericalBodyTriggersRun) {
  World w;
  const BodyId a = w.add(Vector3r(0, 0, 0), Vector3r(2, 0.2, 0.2), false, true);
  const BodyId b = w.add(Vector3r(0, 1.5, 0), Vector3r(0.2, 0.2, 0.2));
  auto col = makeCollider(0.05);
  w.step(col);
  EXPECT_EQ(col.numRuns(), 1);
  EXPECT_FALSE(w.scene.contacts.contains(a, b));
  const Real radius = Vector3r(2, 0.2, 0.2).norm();
  // A turn whose chord at the bounding radius stays below the margin: no run.
  const Real small = 0.9 * 0.05 / radius;
  w.scene.bodies.ori[static_cast<std::size_t>(a)] = Quaternionr(AngleAxisr(small, Vector3r::UnitZ()));
  w.step(col);
  EXPECT_EQ(col.numRuns(), 1);
  // Turning the rod by 90 degrees sweeps it into b: the collider must notice.
  w.scene.bodies.ori[static_cast<std::size_t>(a)] = Quaternionr(AngleAxisr(std::numbers::pi / 2, Vector3r::UnitZ()));
  w.step(col);
  EXPECT_EQ(col.numRuns(), 2);
  EXPECT_TRUE(w.scene.contacts.contains(a, b));
}

TEST(InsertionSortCollider, NegativeVerletDistIsRelativeToSmallestFiniteRadius) {
  World w;
  w.add(Vector3r(0, 0, 0), Vector3r(kInf, kInf, 0), true);  // infinite radius: ignored
  w.add(Vector3r(0, 0, 1), Vector3r(0.3, 0.4, 0));          // radius 0.5
  w.add(Vector3r(3, 0, 1), Vector3r(1, 1, 1));
  auto col = makeCollider(-0.2);
  col.setup(w.scene);
  EXPECT_DOUBLE_EQ(col.effectiveVerletDist(), 0.1);
  w.step(col);
  EXPECT_DOUBLE_EQ(col.effectiveVerletDist(), 0.1);

  World walls;
  walls.add(Vector3r(0, 0, 0), Vector3r(kInf, kInf, 0), true);
  auto col2 = makeCollider(-0.5);
  walls.step(col2);
  walls.step(col2);
  EXPECT_EQ(col2.effectiveVerletDist(), 0.0);
  EXPECT_EQ(col2.numRuns(), 2);
}

TEST(InsertionSortCollider, NeverMissesATouchingPairWhileBodiesMove) {
  World w;
  randomScene(w, 300, 11);
  auto col = makeCollider(0.05, 2);
  std::mt19937_64 rng(3);
  std::normal_distribution<Real> step(0, 0.01), turn(0, 0.01);
  for (int it = 0; it < 150; ++it) {
    w.step(col);
    // Every pair whose exact boxes overlap must be present.
    const auto touching = w.bruteForce(0);
    const auto have = w.pairs();
    for (const auto& p : touching)
      ASSERT_TRUE(have.count(p)) << "iter " << it << " pair " << p.first << "," << p.second;
    for (std::size_t i = 0; i < w.scene.bodies.size(); ++i) {
      if (w.scene.bodies.isFixed(static_cast<BodyId>(i))) continue;
      w.scene.bodies.pos[i] += Vector3r(step(rng), step(rng), step(rng));
      if (w.scene.bodies.aspherical[i] != 0) {
        w.scene.bodies.ori[i] =
            (w.scene.bodies.ori[i] * Quaternionr(AngleAxisr(turn(rng), Vector3r::UnitX()))).normalized();
      }
    }
  }
  EXPECT_GT(col.numRuns(), 3);
  EXPECT_LT(col.numRuns(), 150);
}

TEST(InsertionSortCollider, RejectsBadSortAxis) {
  EXPECT_THROW(makeCollider(0.1, 3), ParamError);
  EXPECT_THROW(makeCollider(0.1, -1), ParamError);
}

TEST(InsertionSortCollider, MissingBoundFunctorIsAParamError) {
  World w;
  w.add(Vector3r(0, 0, 0), Vector3r(1, 1, 1));
  w.scene.boundFunctors = {nullptr};
  auto col = makeCollider(0.1);
  try {
    col.setup(w.scene);
    FAIL() << "expected ParamError";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.pointer(), "/bounders");
  }
}

TEST(InsertionSortCollider, EmptySceneIsFine) {
  World w;
  auto col = makeCollider(0.1);
  col.setup(w.scene);
  w.step(col);
  w.step(col);
  EXPECT_TRUE(w.scene.contacts.empty());
  w.add(Vector3r(0, 0, 0), Vector3r(1, 1, 1));
  w.add(Vector3r(1, 0, 0), Vector3r(1, 1, 1));
  w.step(col);
  EXPECT_EQ(w.scene.contacts.size(), 1u);
}

TEST(InsertionSortCollider, LargeSceneActivationWithTwoThreads) {
  // Above the size where the displacement check itself runs in parallel.
  const int before = omp_get_max_threads();
  omp_set_num_threads(2);
  World w;
  for (int i = 0; i < 40000; ++i) w.add(Vector3r(3.0 * (i % 200), 3.0 * (i / 200), 0), Vector3r(1, 1, 1));
  auto col = makeCollider(0.2);
  w.step(col);
  EXPECT_EQ(col.numRuns(), 1);
  EXPECT_EQ(w.scene.contacts.size(), 0u);
  w.scene.bodies.pos[39999].y() += 0.19;
  w.step(col);
  EXPECT_EQ(col.numRuns(), 1);
  w.scene.bodies.pos[39999].y() += 0.02;
  w.step(col);
  EXPECT_EQ(col.numRuns(), 2);
  w.scene.bodies.pos[12345].x() += 2.7;  // gap 1 - 2.7 < 0: now overlaps body 12346
  w.step(col);
  EXPECT_EQ(col.numRuns(), 3);
  EXPECT_TRUE(w.scene.contacts.contains(12345, 12346));
  EXPECT_EQ(w.scene.contacts.size(), 1u);
  omp_set_num_threads(before);
}

std::vector<std::vector<std::pair<BodyId, BodyId>>> history(int threads) {
  omp_set_dynamic(0);
  omp_set_num_threads(threads);
  World w;
  randomScene(w, 5000, 42);
  auto col = makeCollider(-0.3, 1);
  std::mt19937_64 rng(5);
  std::normal_distribution<Real> step(0, 0.02);
  std::vector<std::vector<std::pair<BodyId, BodyId>>> out;
  for (int it = 0; it < 40; ++it) {
    w.step(col);
    out.push_back(w.orderedPairs());
    for (std::size_t i = 0; i < w.scene.bodies.size(); ++i) {
      if (!w.scene.bodies.isFixed(static_cast<BodyId>(i))) w.scene.bodies.pos[i] += Vector3r(step(rng), 0, step(rng));
    }
    if (it == 20) w.add(Vector3r(5, 5, 5), Vector3r(0.3, 0.3, 0.3));
  }
  EXPECT_GT(col.numRuns(), 5);
  return out;
}

TEST(InsertionSortCollider, IdenticalForOneAndTwoThreads) {
  const int before = omp_get_max_threads();
  const auto one = history(1);
  const auto two = history(2);
  omp_set_num_threads(before);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(one[i], two[i]) << "step " << i;
}

}  // namespace
}  // namespace sudodem

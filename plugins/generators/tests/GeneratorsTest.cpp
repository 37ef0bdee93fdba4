// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "Grid.hpp"
#include "RandomBox.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/Registrar.hpp"

namespace {

using nlohmann::json;
using sudodem::BodyId;
using sudodem::GeneratorContext;
using sudodem::Grid;
using sudodem::Params;
using sudodem::RandomBox;
using sudodem::Rng;
using sudodem::Schema;
using sudodem::Vector3r;

/// Stands in for the scene loader: "builds" a body by drawing its radius from the stream,
/// as a template with "radius": "uniform(a, b)" would.
class FakeContext : public GeneratorContext {
 public:
  FakeContext(std::uint64_t seed, int dim) : rng_(seed), dim_(dim) {}

  struct Body {
    Vector3r pos;
    std::map<std::string, double> vars;
    double radius;
  };
  std::vector<Body> bodies;
  std::vector<Body> retracted;
  long long emits = 0;
  std::function<double(Rng&)> radius = [](Rng&) { return 0.0; };

  BodyId emit(const Vector3r& offset, const Variables& vars) override {
    ++emits;
    Body b{offset, {}, radius(rng_)};
    for (const auto& [k, v] : vars) b.vars[k] = v;
    bodies.push_back(std::move(b));
    return static_cast<BodyId>(bodies.size() - 1);
  }
  double lastBoundingRadius() const override { return bodies.back().radius; }
  void retractLast() override {
    retracted.push_back(bodies.back());
    bodies.pop_back();
  }
  Rng& rng() override { return rng_; }
  int dimension() const override { return dim_; }

 private:
  Rng rng_;
  int dim_;
};

/// The named parameter of a schema (throws if the schema lacks it).
const sudodem::ParamSpec& spec(const Schema& schema, const std::string& name) {
  const sudodem::ParamSpec* p = schema.find(name);
  if (p == nullptr) throw std::logic_error("no parameter " + name);
  return *p;
}

/// Parameters as the kernel passes them: defaults filled in, 2-vectors padded in 2D.
Params params(const Schema& schema, json given) {
  json v = json::object();
  for (const auto& p : schema.params()) {
    if (given.contains(p.name))
      v[p.name] = given[p.name];
    else if (!p.defaultValue.is_null())
      v[p.name] = p.defaultValue;
  }
  for (auto it = given.begin(); it != given.end(); ++it) {
    if (schema.find(it.key()) == nullptr) {
      ADD_FAILURE() << "test passes an undeclared parameter " << it.key();
      continue;
    }
    if (it->is_array() && it->size() == 2 && spec(schema, it.key()).type == sudodem::ParamType::Vector3) {
      v[it.key()].push_back(0.0);
    }
  }
  return Params(v);
}

Grid grid(json given) {
  return *sudodem::construct<Grid>(params(sudodem::declarationOf<Grid>().schema(), std::move(given)));
}
RandomBox randomBox(json given) {
  return *sudodem::construct<RandomBox>(params(sudodem::declarationOf<RandomBox>().schema(), std::move(given)));
}

/// The message of the ParamError `f` throws ("" if none).
template <class F>
std::string invalidArgument(F&& f) {
  try {
    f();
  } catch (const sudodem::ParamError& e) {
    return e.what();
  }
  return "";
}

/// The pointer of the ParamError `f` throws.
template <class F>
std::string pointerOf(F&& f) {
  try {
    f();
  } catch (const sudodem::ParamError& e) {
    return e.pointer();
  }
  return "(no error)";
}

TEST(GeneratorSchemas, EveryParameterIsDocumented) {
  for (const Schema& s : {sudodem::declarationOf<Grid>().schema(), sudodem::declarationOf<RandomBox>().schema()}) {
    for (const auto& p : s.params()) EXPECT_FALSE(p.doc.empty()) << p.name;
  }
  const Schema g = sudodem::declarationOf<Grid>().schema(), r = sudodem::declarationOf<RandomBox>().schema();
  for (const char* n : {"spacing", "origin"}) EXPECT_EQ(spec(g, n).units, "m") << n;
  for (const char* n : {"min", "max", "minGap"}) EXPECT_EQ(spec(r, n).units, "m") << n;
  EXPECT_TRUE(spec(g, "counts").required);
  for (const char* n : {"count", "min", "max"}) EXPECT_TRUE(spec(r, n).required) << n;
}

TEST(GridTest, OrderIsIFastestThenJThenK) {
  FakeContext ctx(0, 3);
  grid({{"counts", {3, 2, 2}}, {"spacing", {1, 10, 100}}, {"origin", {0.5, 0, -1}}}).generate(ctx);
  ASSERT_EQ(ctx.bodies.size(), 12u);
  long long n = 0;
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 3; ++i, ++n) {
        const auto& b = ctx.bodies[static_cast<std::size_t>(n)];
        EXPECT_EQ(b.pos, Vector3r(0.5 + i, 10.0 * j, -1 + 100.0 * k)) << n;
        EXPECT_EQ(b.vars.at("i"), i);
        EXPECT_EQ(b.vars.at("j"), j);
        EXPECT_EQ(b.vars.at("k"), k);
        EXPECT_EQ(b.vars.at("n"), static_cast<double>(n));
      }
    }
  }
}

TEST(GridTest, ZeroSpacingLeavesPlacementToTheTemplate) {
  FakeContext ctx(0, 3);
  grid({{"counts", {5, 5, 20}}}).generate(ctx);
  ASSERT_EQ(ctx.bodies.size(), 500u);
  for (const auto& b : ctx.bodies) EXPECT_EQ(b.pos, Vector3r::Zero());
  EXPECT_EQ(ctx.bodies.back().vars.at("k"), 19);
  EXPECT_EQ(ctx.bodies.back().vars.at("n"), 499);
}

TEST(GridTest, TwoDimensional) {
  FakeContext ctx(0, 2);
  grid({{"counts", {2, 3}}, {"spacing", {1, 2}}}).generate(ctx);
  ASSERT_EQ(ctx.bodies.size(), 6u);
  EXPECT_EQ(ctx.bodies[5].pos, Vector3r(1, 4, 0));
  EXPECT_EQ(ctx.bodies[5].vars.at("k"), 0);
  FakeContext flat(0, 2);
  grid({{"counts", {2, 3, 1}}}).generate(flat);
  EXPECT_EQ(flat.bodies.size(), 6u);
}

TEST(GridTest, BadCounts) {
  auto ctorError = [](json counts) { return invalidArgument([&] { grid({{"counts", counts}}); }); };
  EXPECT_NE(ctorError(5).find("'counts' must be an array [nx, ny, nz]"), std::string::npos);
  EXPECT_NE(ctorError({1, 2, 3, 4}).find("'counts' must be an array"), std::string::npos);
  EXPECT_NE(ctorError({1}).find("'counts' must be an array"), std::string::npos);
  EXPECT_NE(ctorError({1, 0, 3}).find("'counts'[1] must be a positive integer, not 0"), std::string::npos);
  EXPECT_NE(ctorError({1, 2, -3}).find("'counts'[2] must be a positive integer, not -3"), std::string::npos);
  EXPECT_NE(ctorError({1, 2.5, 3}).find("'counts'[1] must be a positive integer, not 2.5"), std::string::npos);
  EXPECT_NE(ctorError({"nx", 2, 3}).find("expressions are not accepted"), std::string::npos);
  EXPECT_NE(ctorError({true, 2, 3}).find("'counts'[0] must be a positive integer"), std::string::npos);
  EXPECT_NE(ctorError({100000, 100000, 100000}).find("more bodies than a scene can hold"), std::string::npos);
  EXPECT_EQ(ctorError({2.0, 2, 2}), "");
  EXPECT_EQ(pointerOf([] { grid({{"counts", {1, 2, -3}}}); }), "/counts/2");
  EXPECT_EQ(pointerOf([] { grid({{"counts", 5}}); }), "/counts");

  FakeContext ctx3(0, 3);
  EXPECT_NE(invalidArgument([&] {
              grid({{"counts", {2, 2}}}).generate(ctx3);
            }).find("the scene is 3D"),
            std::string::npos);
  FakeContext ctx2(0, 2);
  EXPECT_NE(invalidArgument([&] {
              grid({{"counts", {2, 2, 3}}}).generate(ctx2);
            }).find("the scene is 2D"),
            std::string::npos);
  EXPECT_TRUE(ctx3.bodies.empty());
  EXPECT_TRUE(ctx2.bodies.empty());
}

std::vector<Vector3r> positions(const FakeContext& ctx) {
  std::vector<Vector3r> p;
  for (const auto& b : ctx.bodies) p.push_back(b.pos);
  return p;
}

TEST(RandomBoxTest, ReproducibleFromTheSeed) {
  const json cfg = {{"count", 200}, {"min", {0, 0, 0}}, {"max", {1, 2, 3}}, {"minGap", 0.01}};
  auto run = [&](std::uint64_t seed) {
    auto ctx = std::make_unique<FakeContext>(seed, 3);
    ctx->radius = [](Rng& r) { return r.uniform(0.02, 0.05); };
    randomBox(cfg).generate(*ctx);
    return ctx;
  };
  const auto pa = run(7), pb = run(7), pc = run(8);
  const FakeContext &a = *pa, &b = *pb, &c = *pc;
  ASSERT_EQ(a.bodies.size(), 200u);
  EXPECT_EQ(positions(a), positions(b));
  EXPECT_NE(positions(a), positions(c));
  for (std::size_t i = 0; i < a.bodies.size(); ++i) EXPECT_EQ(a.bodies[i].radius, b.bodies[i].radius);
  for (std::size_t i = 0; i < a.bodies.size(); ++i) EXPECT_EQ(a.bodies[i].vars.at("n"), static_cast<double>(i));
}

TEST(RandomBoxTest, OverlapsAllowedIsPlainUniformSampling) {
  FakeContext ctx(3, 3);
  ctx.radius = [](Rng&) { return 0.3; };
  randomBox({{"count", 1000}, {"min", {-1, -1, -1}}, {"max", {1, 1, 1}}, {"keepInside", false}}).generate(ctx);
  ASSERT_EQ(ctx.bodies.size(), 1000u);
  EXPECT_EQ(ctx.emits, 1000);  // nothing to test, nothing rebuilt
  // The stream: x, y, z of body 0 come first.
  Rng ref(3);
  const double x = ref.uniform(-1, 1), y = ref.uniform(-1, 1), z = ref.uniform(-1, 1);
  EXPECT_EQ(ctx.bodies[0].pos, Vector3r(x, y, z));
  Vector3r mean = Vector3r::Zero();
  for (const auto& b : ctx.bodies) {
    EXPECT_TRUE((b.pos.array() >= -1).all() && (b.pos.array() < 1).all());
    mean += b.pos / 1000.0;
  }
  EXPECT_LT(mean.norm(), 0.1);
}

TEST(RandomBoxTest, KeepInsideKeepsTheBoundingSphereInTheBox) {
  FakeContext ctx(11, 3);
  ctx.radius = [](Rng& r) { return r.uniform(0.1, 0.4); };
  randomBox({{"count", 500}, {"min", {0, 0, 0}}, {"max", {1, 1, 2}}}).generate(ctx);
  ASSERT_EQ(ctx.bodies.size(), 500u);
  for (const auto& b : ctx.bodies) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(b.pos[a] - b.radius, 0);
      EXPECT_LE(b.pos[a] + b.radius, a == 2 ? 2 : 1);
    }
  }
}

/// RandomBox's documented algorithm written plainly (all pairs tested): the grid hash must
/// make exactly the same decisions.
std::vector<Vector3r> referencePlacement(std::uint64_t seed, int count, double lo, double hi, double gap,
                                         const std::function<double(Rng&)>& radius) {
  Rng rng(seed);
  std::vector<Vector3r> pos;
  std::vector<double> rad;
  for (int n = 0; n < count; ++n) {
    const Rng before = rng;
    const double r = radius(rng);  // the probe
    for (int attempt = 0; attempt < 1000; ++attempt) {
      Vector3r p;
      for (int a = 0; a < 3; ++a) p[a] = rng.uniform(lo + r, hi - r);
      bool free = true;
      for (std::size_t s = 0; s < pos.size() && free; ++s) free = (pos[s] - p).norm() >= r + rad[s] + gap;
      if (!free) continue;
      Rng rebuilt = before;
      radius(rebuilt);  // the final build draws the same numbers again
      pos.push_back(p);
      rad.push_back(r);
      break;
    }
    if (pos.size() != static_cast<std::size_t>(n + 1)) ADD_FAILURE() << "reference could not place body " << n;
  }
  return pos;
}

TEST(RandomBoxTest, MinGapBetweenBoundingSpheres) {
  for (double gap : {0.0, 0.05}) {
    FakeContext ctx(5, 3);
    ctx.radius = [](Rng& r) { return r.uniform(0.02, 0.05); };
    randomBox({{"count", 200}, {"min", {0, 0, 0}}, {"max", {1, 1, 1}}, {"minGap", gap}}).generate(ctx);
    ASSERT_EQ(ctx.bodies.size(), 200u);
    EXPECT_EQ(positions(ctx), referencePlacement(5, 200, 0, 1, gap, ctx.radius)) << "gap " << gap;
    for (std::size_t i = 0; i < ctx.bodies.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        const auto& a = ctx.bodies[i];
        const auto& b = ctx.bodies[j];
        EXPECT_GE((a.pos - b.pos).norm(), a.radius + b.radius + gap) << i << " " << j;
      }
    }
  }
}

TEST(RandomBoxTest, RejectionsKeepTheBodysSize) {
  // Dense enough that many candidates are rejected; each placed body must still be the one
  // the template drew first (the probe), so large bodies are not filtered out.
  FakeContext ctx(9, 3);
  ctx.radius = [](Rng& r) { return r.uniform(0.05, 0.08); };
  randomBox({{"count", 100}, {"min", {0, 0, 0}}, {"max", {1, 1, 1}}, {"minGap", 0}}).generate(ctx);
  ASSERT_EQ(ctx.bodies.size(), 100u);
  ASSERT_EQ(ctx.retracted.size(), 100u);  // one probe per body
  for (std::size_t i = 0; i < ctx.bodies.size(); ++i) EXPECT_EQ(ctx.bodies[i].radius, ctx.retracted[i].radius);
}

TEST(RandomBoxTest, TwoDimensional) {
  FakeContext ctx(1, 2);
  ctx.radius = [](Rng&) { return 0.05; };
  randomBox({{"count", 30}, {"min", {0, 0}}, {"max", {1, 1}}, {"minGap", 0.01}}).generate(ctx);
  ASSERT_EQ(ctx.bodies.size(), 30u);
  for (const auto& b : ctx.bodies) EXPECT_EQ(b.pos.z(), 0);
  for (std::size_t i = 0; i < ctx.bodies.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE((ctx.bodies[i].pos - ctx.bodies[j].pos).norm(), 0.11);
  }
}

TEST(RandomBoxTest, TooManyAttempts) {
  FakeContext ctx(2, 3);
  ctx.radius = [](Rng&) { return 0.3; };
  // At most 8 spheres of radius 0.3 fit in a unit cube (centres in [0.3, 0.7]^3, 0.6 apart).
  const std::string msg = invalidArgument([&] {
    randomBox({{"count", 10}, {"min", {0, 0, 0}}, {"max", {1, 1, 1}}, {"minGap", 0}, {"maxAttempts", 50}})
        .generate(ctx);
  });
  EXPECT_NE(msg.find("bodies: no free position for body"), std::string::npos) << msg;
  EXPECT_NE(msg.find("in 50 attempts (maxAttempts)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("placed " + std::to_string(ctx.bodies.size()) + " of 10 bodies"), std::string::npos) << msg;
}

TEST(RandomBoxTest, BoxTooSmallForTheirVolumeFailsWithoutSearching) {
  // Two spheres of radius 0.5 (0.524 m^3 each) cannot share a unit cube however packed: the
  // second is refused by volume before any of its 1e8 allowed candidates is drawn (the rejection
  // budget case, which takes seconds, is tests/errors/generator-rejection-budget).
  FakeContext ctx(2, 3);
  ctx.radius = [](Rng&) { return 0.5; };
  const std::string msg = invalidArgument([&] {
    randomBox({{"count", 100}, {"min", {0, 0, 0}}, {"max", {1, 1, 1}}, {"minGap", 0}, {"maxAttempts", 100000000}})
        .generate(ctx);
  });
  EXPECT_NE(msg.find("placed 1 of 100 bodies: the box cannot hold body 1"), std::string::npos) << msg;
  EXPECT_EQ(ctx.bodies.size(), 1u);
}

TEST(RandomBoxTest, MaxAttemptsRange) {
  const Schema& s = sudodem::declarationOf<RandomBox>().schema();
  EXPECT_EQ(spec(s, "maxAttempts").max, 1e8);
}

TEST(RandomBoxTest, BodyLargerThanTheBox) {
  FakeContext ctx(2, 3);
  ctx.radius = [](Rng&) { return 0.6; };
  const std::string msg = invalidArgument([&] {
    randomBox({{"count", 1}, {"min", {0, 0, 0}}, {"max", {1, 1, 1}}}).generate(ctx);
  });
  EXPECT_NE(msg.find("does not fit in the box along x"), std::string::npos) << msg;
  FakeContext unbounded(2, 3);
  unbounded.radius = [](Rng&) { return std::numeric_limits<double>::infinity(); };
  EXPECT_NE(invalidArgument([&] {
              randomBox({{"count", 1}, {"min", {0, 0, 0}}, {"max", {1, 1, 1}}}).generate(unbounded);
            }).find("unbounded shape"),
            std::string::npos);
}

TEST(RandomBoxTest, BoxValidation) {
  EXPECT_NE(invalidArgument([] {
              randomBox({{"count", 1}, {"min", {0, 0, 0}}, {"max", {0, 1, 1}}});
            }).find("'max' must be larger than 'min' along x (min 0, max 0)"),
            std::string::npos);
  const std::string both = invalidArgument([] { randomBox({{"count", 1}, {"min", {0, 2, 5}}, {"max", {1, 1, 1}}}); });
  EXPECT_NE(both.find("along y"), std::string::npos) << both;
  EXPECT_NE(both.find("along z"), std::string::npos) << both;
  EXPECT_EQ(pointerOf([] { randomBox({{"count", 1}, {"min", {0, 2, 5}}, {"max", {1, 1, 1}}}); }), "/max");
  EXPECT_EQ(pointerOf([] { randomBox({{"count", 1}, {"min", {0, 0, 0}}, {"max", {1, 0, 1}}}); }), "/max/1");
  // A flat z is fine for the constructor (2D), but not in a 3D scene.
  auto flat = randomBox({{"count", 1}, {"min", {0, 0}}, {"max", {1, 1}}});
  FakeContext ctx3(0, 3);
  EXPECT_NE(invalidArgument([&] { flat.generate(ctx3); }).find("along z in a 3D scene"), std::string::npos);
  FakeContext ctx2(0, 2);
  flat.generate(ctx2);
  EXPECT_EQ(ctx2.bodies.size(), 1u);
}

// Speed is measured, not asserted (a loaded or sanitized build is slower): the time is
// recorded as a test property only.
TEST(RandomBoxTest, FiveThousandBodiesAtAModerateDensity) {
  FakeContext ctx(42, 3);
  ctx.radius = [](Rng& r) { return r.uniform(0.5, 1.0); };
  const auto t0 = std::chrono::steady_clock::now();
  // Volume fraction about 0.22 of bounding spheres.
  randomBox({{"count", 5000}, {"min", {0, 0, 0}}, {"max", {40, 40, 40}}, {"minGap", 0}}).generate(ctx);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(ctx.bodies.size(), 5000u);
  RecordProperty("seconds", std::to_string(s));
  // Spot-check the gap rule on all pairs (12.5 million distances).
  long long bad = 0;
  for (std::size_t i = 0; i < ctx.bodies.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const auto& a = ctx.bodies[i];
      const auto& b = ctx.bodies[j];
      if ((a.pos - b.pos).squaredNorm() < (a.radius + b.radius) * (a.radius + b.radius)) ++bad;
    }
  }
  EXPECT_EQ(bad, 0);
}

}  // namespace

namespace {

// The kernel refuses a scene too large for the memory from plannedBodies() alone, so it
// must be exactly what generate() makes, and known without generating.
TEST(PlannedBodiesTest, GridPlansWhatItGenerates) {
  for (const json& counts : {json{3, 2, 2}, json{1, 1, 1}, json{7, 5, 1}}) {
    FakeContext ctx(0, 3);
    const Grid g = grid({{"counts", counts}, {"spacing", {1, 1, 1}}});
    const long long planned = g.plannedBodies(3);
    g.generate(ctx);
    EXPECT_EQ(planned, static_cast<long long>(ctx.bodies.size())) << counts.dump();
  }
  FakeContext flat(0, 2);
  const Grid g2 = grid({{"counts", {4, 3}}, {"spacing", {1, 1}}});
  EXPECT_EQ(g2.plannedBodies(2), 12);
  g2.generate(flat);
  EXPECT_EQ(flat.bodies.size(), 12u);
  // A grid that does not fit the dimension makes nothing (generate() refuses it).
  EXPECT_EQ(g2.plannedBodies(3), 0);
  EXPECT_EQ(grid({{"counts", {2, 2, 3}}}).plannedBodies(2), 0);
  // Two billion bodies are planned instantly, none built.
  EXPECT_EQ(grid({{"counts", {2000, 1000, 1000}}}).plannedBodies(3), 2000000000LL);
}

TEST(PlannedBodiesTest, RandomBoxPlansWhatItGenerates) {
  FakeContext ctx(5, 3);
  ctx.radius = [](Rng& r) { return r.uniform(0.01, 0.02); };
  const RandomBox b = randomBox({{"count", 321}, {"min", {0, 0, 0}}, {"max", {1, 1, 1}}, {"minGap", 0.0}});
  EXPECT_EQ(b.plannedBodies(3), 321);
  b.generate(ctx);
  EXPECT_EQ(ctx.bodies.size(), 321u);
  EXPECT_EQ(randomBox({{"count", 2000000000}, {"min", {0, 0, 0}}, {"max", {1, 1, 1}}}).plannedBodies(3), 2000000000LL);
}

}  // namespace

// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "Recorder.hpp"
#include "sudodem/Engine.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/Registrar.hpp"
#include "sudodem/Shape.hpp"

namespace {

using nlohmann::json;
using sudodem::Params;
using sudodem::Real;
using sudodem::Recorder;
using sudodem::Scene;
using sudodem::Vector3r;
namespace fs = std::filesystem;

class FakeShape : public sudodem::Shape {
 public:
  Real volume() const override { return 1; }
  sudodem::MassProperties massProperties(Real density) const override { return {density, Vector3r(1, 2, 3)}; }
  Real boundingRadius() const override { return 1; }
};

/// An engine with one attribute, for "<label>.<attr>" columns.
class FakeEngine : public sudodem::Engine {
 public:
  explicit FakeEngine(const std::string& l) { label = l; }
  void run(Scene&) override {}
  bool attribute(std::string_view name, double& v) const override {
    if (name == "energy") {
      v = energy;
      return true;
    }
    if (name == "stress.zz") {
      v = -2.5;
      return true;
    }
    return false;
  }
  std::vector<std::string> attributeNames() const override { return {"energy", "stress.zz"}; }
  double energy = 0.125;
};

/// The parameters as the kernel would pass them: every schema default filled in.
Params params(json given) {
  json v = json::object();
  const sudodem::Schema schema = sudodem::declarationOf<Recorder>().schema();
  for (const auto& p : schema.params()) {
    if (given.contains(p.name))
      v[p.name] = given[p.name];
    else if (!p.defaultValue.is_null())
      v[p.name] = p.defaultValue;
  }
  for (auto it = given.begin(); it != given.end(); ++it) {
    if (!v.contains(it.key())) ADD_FAILURE() << "test passes an undeclared parameter " << it.key();
  }
  return Params(v);
}

std::shared_ptr<Recorder> recorder(json given) { return sudodem::construct<Recorder>(params(std::move(given))); }

/// The constructor's error as "<pointer>: <message>", or "" if it accepts the parameters.
std::string errorOf(json given) {
  try {
    recorder(std::move(given));
  } catch (const sudodem::ParamError& e) {
    return e.pointer() + ": " + e.what();
  }
  return "";
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class RecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::path(::testing::TempDir()) /
          ("recorder-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    scene.outputDir = dir;
    scene.dt = 0.25;
    auto& b = scene.bodies;
    for (int i = 0; i < 3; ++i) {
      const auto id = b.add(std::make_shared<FakeShape>(), 0, Vector3r(i, 10 + i, 0.1 * i));
      b.mass[static_cast<std::size_t>(id)] = 2650.0 + i;
      b.inertia[static_cast<std::size_t>(id)] = Vector3r(1, 2, 3);
    }
    b.vel[1] = Vector3r(0.5, -0.25, 1e-7);
    b.angVel[2] = Vector3r(1, 2, 3);
    b.force[0] = Vector3r(0, 0, -9.8);
    b.torque[0] = Vector3r(4, 5, 6);
    b.ori[1] = sudodem::Quaternionr(0.5, 0.5, 0.5, 0.5);
    // Contact 0-1 is real; 1-2 is only potential.
    scene.contacts.insert(1, 0);
    scene.contacts.insert(1, 2);
    auto* c = scene.contacts.find(0, 1);
    ASSERT_NE(c, nullptr);
    c->geom = std::make_unique<sudodem::IGeom>();
    c->phys = std::make_unique<sudodem::IPhys>();
    c->geom->normal = Vector3r(0, 0, 1);
    c->geom->contactPoint = Vector3r(0.5, 1.5, 2.5);
    c->geom->penetrationDepth = 1e-3;
    c->phys->normalForce = Vector3r(0, 0, 100);
    c->phys->shearForce = Vector3r(1, -2, 0);
    scene.engines.push_back(std::make_shared<FakeEngine>("servo"));
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }

  /// Runs rec.setup, then `rows` rows at the given steps, then finish; returns the file.
  std::string record(Recorder& rec, const std::vector<long long>& steps) {
    rec.setup(scene);
    for (long long s : steps) {
      scene.iter = s;
      scene.time = static_cast<Real>(s) * scene.dt;
      rec.run(scene);
    }
    rec.finish(scene);
    return readFile(rec.path());
  }

  fs::path dir;
  Scene scene;
};

TEST(RecorderSchema, EveryParameterIsDocumented) {
  const auto s = sudodem::declarationOf<Recorder>().schema();
  for (const auto& p : s.params()) EXPECT_FALSE(p.doc.empty()) << p.name;
  for (const char* n : {"file", "header", "columns", "separator", "precision", "append", "iterPeriod", "virtPeriod"}) {
    EXPECT_NE(s.find(n), nullptr) << n;
  }
  for (const char* n : {"file", "columns"}) {
    const auto* spec = s.find(n);
    ASSERT_NE(spec, nullptr);
    EXPECT_TRUE(spec->required) << n;
  }
}

TEST(RecorderColumns, GoodColumnsExpand) {
  auto r = recorder({{"file", "x.dat"},
                     {"columns",
                      {"iter", "time", "body[0].pos", "body[1].ori", "body[2].mass", "contact(0,1).normal",
                       "contact( 0 , 1 ).depth", "count(bodies)", "count(contacts)", "servo.energy", "body[ 3 ].vel.y",
                       "body[0].angVel.z", "body[0].inertia.x", "body[0].force", "body[0].torque.x",
                       "contact(1,2).fn.z", "contact(1,2).fs", "contact(1,2).point.y", " iter "}}});
  EXPECT_EQ(r->columnCount(), 1u + 1 + 3 + 4 + 1 + 3 + 1 + 1 + 1 + 1 + 1 + 1 + 1 + 3 + 1 + 1 + 3 + 1 + 1);
}

TEST(RecorderColumns, BadColumnsAreNamed) {
  struct Case {
    std::string column, expect;
  };
  const std::vector<Case> cases = {
      {"body[0].pos.w", "'w' is not a component of pos"},
      {"body[x].pos.x", "body index must be a non-negative integer"},
      {"body[-1].pos.x", "body index must be a non-negative integer"},
      {"body[0.pos.x", "expected ']'"},
      {"body[0]", "expected '.<attribute>'"},
      {"body[0].speed", "unknown body attribute 'speed'"},
      {"body[0].poss.x", "did you mean 'pos'"},
      {"body[0].mass.x", "mass is a number"},
      {"body[0].ori.v", "not a component of ori"},
      {"body[0].pos.x.y", "unexpected '.y'"},
      {"body[0].pos.", "expected a component name"},
      {"contact(0).depth", "expected ','"},
      {"contact(1,1).depth", "two different bodies"},
      {"contact(0,1).depth.x", "depth is a number"},
      {"contact(0,1).force", "unknown contact attribute 'force'"},
      {"contact(0,1).fn.q", "'q' is not a component of fn"},
      {"count(walls)", "count(bodies) or count(contacts)"},
      {"itr", "did you mean 'iter'?"},
      {"", "must not be empty"},
      {"label.", "not a column I know"},
      {"bodies[0].pos", "not a column I know"},
  };
  for (const auto& c : cases) {
    const std::string msg = errorOf({{"file", "x.dat"}, {"columns", {"iter", c.column}}});
    EXPECT_EQ(msg.rfind("/columns/1: column '" + c.column + "': ", 0), 0u) << c.column << " -> " << msg;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.column << " -> " << msg;
    EXPECT_NE(msg.find("accepted columns: iter, time"), std::string::npos) << msg;
  }
}

TEST(RecorderColumns, AllBadColumnsReportedAtOnce) {
  const std::string msg = errorOf({{"file", "x.dat"}, {"columns", {"itr", "iter", "body[0].x"}}});
  EXPECT_EQ(msg.rfind("/columns: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("columns[0] 'itr'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("columns[2] 'body[0].x'"), std::string::npos) << msg;
}

TEST(RecorderColumns, OtherParameters) {
  EXPECT_EQ(errorOf({{"file", "x.dat"}, {"columns", json::array()}}),
            "/columns: 'columns' must name at least one column");
  EXPECT_EQ(errorOf({{"file", " "}, {"columns", {"iter"}}}), "/file: 'file' must name a file");
  EXPECT_EQ(errorOf({{"file", "x"}, {"columns", {"iter"}}, {"separator", ""}}).rfind("/separator: 'separator'", 0), 0u);
  const std::string both = errorOf({{"file", ""}, {"columns", {"itr"}}});
  EXPECT_EQ(both.rfind(": 'file' must name a file; columns[0] 'itr': ", 0), 0u) << both;
}

TEST_F(RecorderTest, SetupChecksIndicesAndEngines) {
  auto setupError = [&](const std::string& column) -> std::string {
    auto r = recorder({{"file", "x.dat"}, {"columns", {"iter", column}}});
    try {
      r->setup(scene);
    } catch (const sudodem::ParamError& e) {
      return e.pointer() + ": " + e.what();
    }
    return "";
  };
  EXPECT_EQ(setupError("body[3].pos"),
            "/columns/1: column 'body[3].pos': body index 3 is out of range (the scene has 3 bodies, 0..2)");
  EXPECT_NE(setupError("contact(0,7).fn.x").find("body index 7 is out of range"), std::string::npos);
  EXPECT_NE(setupError("contact(9,0).fn.x").find("body index 9 is out of range"), std::string::npos);
  const auto label = setupError("srvo.energy");
  EXPECT_NE(label.find("no engine is labelled 'srvo'; did you mean 'servo'? (engine labels: servo)"), std::string::npos)
      << label;
  const auto attr = setupError("servo.enrgy");
  EXPECT_NE(attr.find("has no attribute 'enrgy'; did you mean 'energy'? (attributes: energy, stress.zz)"),
            std::string::npos)
      << attr;
  // A failed setup leaves no file behind.
  EXPECT_FALSE(fs::exists(dir / "x.dat"));
  EXPECT_EQ(setupError("servo.energy"), "");
  EXPECT_EQ(setupError("servo.stress.zz"), "");
}

TEST_F(RecorderTest, WritesIterTimeAndBodyValues) {
  auto r =
      recorder({{"file", "data.dat"},
                {"columns",
                 {"iter", "time", "body[0].pos", "body[1].vel.x", "body[1].vel.z", "body[2].angVel.y", "body[1].ori",
                  "body[2].mass", "body[0].inertia.z", "body[0].force.z", "body[0].torque", "count(bodies)"}}});
  const std::string text = record(*r, {10000, 20000});
  EXPECT_EQ(r->path(), dir / "data.dat");
  EXPECT_EQ(text,
            "10000 2500 0 10 0 0.5 1e-07 2 0.5 0.5 0.5 0.5 2652 3 -9.8 4 5 6 3\n"
            "20000 5000 0 10 0 0.5 1e-07 2 0.5 0.5 0.5 0.5 2652 3 -9.8 4 5 6 3\n");
  EXPECT_EQ(r->rowsWritten(), 2);
  double rows = 0;
  EXPECT_TRUE(r->attribute("rows", rows));
  EXPECT_EQ(rows, 2.0);
}

TEST_F(RecorderTest, WritesContactValues) {
  auto r = recorder({{"file", "c.dat"},
                     {"columns",
                      {"contact(0,1).depth", "contact(0,1).normal", "contact(0,1).fn.z", "contact(0,1).fs",
                       "contact(0,1).point", "contact(1,0).normal.z", "contact(1,0).fn.z", "contact(1,0).point.z",
                       "contact(1,2).depth", "contact(1,2).fn.z", "contact(0,2).normal.z", "count(contacts)"}}});
  const std::string text = record(*r, {0});
  // The contact stores (0, 1): seen from body 1 its directed quantities change sign.
  EXPECT_EQ(text, "0.001 0 0 1 100 1 -2 0 0.5 1.5 2.5 -1 -100 2.5 0 0 0 1\n");
}

TEST_F(RecorderTest, EngineAttributesAndSeparator) {
  auto r = recorder({{"file", "e.csv"}, {"separator", ","}, {"columns", {"iter", "servo.energy", "servo.stress.zz"}}});
  r->setup(scene);
  scene.iter = 5;
  r->run(scene);
  static_cast<FakeEngine&>(*scene.engines[0]).energy = 3;
  scene.iter = 6;
  r->run(scene);
  r->finish(scene);
  EXPECT_EQ(readFile(r->path()), "5,0.125,-2.5\n6,3,-2.5\n");
}

TEST_F(RecorderTest, HeaderAndAppend) {
  auto r1 = recorder({{"file", "h.dat"}, {"header", "iter, x, y, z"}, {"columns", {"iter", "body[0].pos"}}});
  EXPECT_EQ(record(*r1, {1}), "iter, x, y, z\n1 0 10 0\n");
  // Truncated again unless append.
  auto r2 = recorder({{"file", "h.dat"}, {"header", "iter, x, y, z"}, {"columns", {"iter"}}});
  EXPECT_EQ(record(*r2, {2}), "iter, x, y, z\n2\n");
  // Appending to a non-empty file does not repeat the header.
  auto r3 = recorder({{"file", "h.dat"}, {"header", "iter, x, y, z"}, {"append", true}, {"columns", {"iter"}}});
  EXPECT_EQ(record(*r3, {3}), "iter, x, y, z\n2\n3\n");
  // Appending to a new file writes it.
  auto r4 = recorder({{"file", "new.dat"}, {"header", "# n"}, {"append", true}, {"columns", {"iter"}}});
  EXPECT_EQ(record(*r4, {4}), "# n\n4\n");
  // No header by default.
  auto r5 = recorder({{"file", "none.dat"}, {"columns", {"iter"}}});
  EXPECT_EQ(record(*r5, {5}), "5\n");
}

TEST_F(RecorderTest, EachRowIsFlushed) {
  auto r = recorder({{"file", "f.dat"}, {"header", "h"}, {"columns", {"iter"}}});
  r->setup(scene);
  EXPECT_EQ(readFile(r->path()), "h\n");
  scene.iter = 7;
  r->run(scene);
  EXPECT_EQ(readFile(r->path()), "h\n7\n");  // before finish()
  r->finish(scene);
  EXPECT_THROW(r->run(scene), std::logic_error);
}

TEST_F(RecorderTest, PathsAndOpenErrors) {
  auto nested = recorder({{"file", "sub/dir/n.dat"}, {"columns", {"iter"}}});
  record(*nested, {1});
  EXPECT_TRUE(fs::exists(dir / "sub" / "dir" / "n.dat"));

  const fs::path abs = dir / "abs.dat";
  scene.outputDir = dir / "elsewhere";
  auto absolute = recorder({{"file", abs.string()}, {"columns", {"iter"}}});
  record(*absolute, {1});
  EXPECT_EQ(absolute->path(), abs);
  EXPECT_EQ(readFile(abs), "1\n");

  std::ofstream(dir / "plain") << "x";
  scene.outputDir = dir;
  auto bad = recorder({{"file", "plain/d.dat"}, {"columns", {"iter"}}});
  try {
    bad->setup(scene);
    FAIL() << "opening a file below a regular file must fail";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("cannot open '" + (dir / "plain" / "d.dat").string() + "' for writing: Not a directory"),
              std::string::npos)
        << msg;
  }
}

TEST_F(RecorderTest, BodiesRemovedLaterGiveNaN) {
  auto r = recorder({{"file", "n.dat"}, {"columns", {"body[2].pos.x", "body[2].ori.w", "body[2].mass"}}});
  r->setup(scene);
  scene.bodies.pos.pop_back();
  scene.bodies.ori.pop_back();
  scene.bodies.mass.pop_back();
  r->run(scene);
  r->finish(scene);
  EXPECT_EQ(readFile(r->path()), "nan nan nan\n");
}

TEST_F(RecorderTest, PeriodicActivationAsInSudoDEM) {
  // Example 0: iterPeriod 10000 first fires at step 10000, not at step 0.
  auto r = recorder({{"file", "p.dat"}, {"iterPeriod", 10000}, {"columns", {"iter"}}});
  r->setup(scene);
  for (scene.iter = 0; scene.iter <= 30000; ++scene.iter) {
    if (r->isActivated(scene)) r->run(scene);
  }
  r->finish(scene);
  EXPECT_EQ(readFile(r->path()), "10000\n20000\n30000\n");
}

std::string formatted(double v, int precision = 0) {
  std::string s;
  Recorder::appendNumber(s, v, precision);
  return s;
}

TEST(RecorderFormat, ShortestRoundTrip) {
  EXPECT_EQ(formatted(0.0), "0");
  EXPECT_EQ(formatted(-0.0), "0");
  EXPECT_EQ(formatted(0.1), "0.1");
  EXPECT_EQ(formatted(9.95588676912), "9.95588676912");
  EXPECT_EQ(formatted(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(formatted(10000), "10000");
  EXPECT_EQ(formatted(1e-5), "1e-05");
  EXPECT_EQ(formatted(-2.5e300), "-2.5e+300");
  EXPECT_EQ(formatted(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(formatted(-std::numeric_limits<double>::infinity()), "-inf");
  // Every double reads back exactly.
  std::uint64_t x = 88172645463325252ULL;
  for (int i = 0; i < 20000; ++i) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    double v;
    std::memcpy(&v, &x, sizeof v);
    if (!std::isfinite(v) || v == 0) continue;
    const std::string s = formatted(v);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
  }
}

TEST(RecorderFormat, SignificantDigits) {
  EXPECT_EQ(formatted(9.95588676912, 6), "9.95589");
  EXPECT_EQ(formatted(1.0 / 3.0, 3), "0.333");
  EXPECT_EQ(formatted(123456789.0, 3), "1.23e+08");
  EXPECT_EQ(formatted(0.5, 12), "0.5");
}

TEST_F(RecorderTest, PrecisionApplies) {
  auto r = recorder({{"file", "q.dat"}, {"precision", 4}, {"columns", {"iter", "time", "body[0].pos.z"}}});
  scene.bodies.pos[0].z() = 9.95588676912;
  EXPECT_EQ(record(*r, {123456789}), "123456789 3.086e+07 9.956\n");
}

}  // namespace

// SPDX-License-Identifier: GPL-3.0-or-later
// 2D scenes ("dimension": 2): shapes that do not fit the dimension are refused (bodies,
// generator templates) with the list of those that do; orientations are turns about z (an
// angle, a quaternion about z, randomOrientation() uniform in the angle); angVel is the spin
// about z; bodies lie and move in z = 0. The body keys 'mass' and 'inertia' override the
// shape's, and survive a checkpoint. A 2D scene with contacts, friction and walls never
// leaves the plane.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "Fakes.hpp"
#include "TestKernel.hpp"
#include "sudodem/PlaneShape.hpp"
#include "sudodem/kernel/CheckpointFile.hpp"
#include "sudodem/kernel/ComponentFactory.hpp"
#include "sudodem/kernel/SceneLoader.hpp"

namespace sudodem {
namespace {

using fakes::hasProblem;
using fakes::listProblems;
using nlohmann::json;

/// Planar only, like a disk.
class FakeDisk : public fakes::FakeBall {
 public:
  static void declare(Declaration<FakeDisk>& d) {
    d.real("radius", &FakeDisk::radius, 0, "size").required().min(0, true).units("m");
  }
  bool fitsDimension(int dimension) const override { return dimension == 2; }
};
/// Space only, like a superquadric.
class FakeBlock : public fakes::FakeBall {
 public:
  static void declare(Declaration<FakeBlock>& d) {
    d.real("radius", &FakeBlock::radius, 0, "size").required().min(0, true).units("m");
  }
  bool fitsDimension(int dimension) const override { return dimension == 3; }
};
/// The SDK's plane (both dimensions unless normal to z), with its axis as a parameter.
class FakePlane : public PlaneShape {
 public:
  static void declare(Declaration<FakePlane>& d) { d.integer("axis", &FakePlane::axis, 0, "normal axis").range(0, 2); }
};
/// Cannot be built without real input: left out of the lists, whatever it fits.
class FakeBroken : public fakes::FakeBall {
 public:
  static void declare(Declaration<FakeBroken>& d) {
    d.real("radius", &FakeBroken::radius, 0, "size").required().min(0, true).units("m");
  }
  void configure() override { throw std::invalid_argument("never built"); }
};

struct TwoDimensionFixture : ::testing::Test {
  std::unique_ptr<Kernel> kernel = [] {
    auto k = fakes::fakeKernel();
    auto& r = k->registry();
    r.setCurrentPlugin("fakes");
    fakes::component<FakeDisk>(r, Kind::Shape, "Disk", "planar fake");
    fakes::component<FakeBlock>(r, Kind::Shape, "Block", "spatial fake");
    fakes::component<FakePlane>(r, Kind::Shape, "Plane", "a plane");
    fakes::component<FakeBroken>(r, Kind::Shape, "Broken", "never built");
    fakes::boundFunctor<fakes::FakeBound>(r, "Bo1_Disk", "Disk", "bounds");
    fakes::boundFunctor<fakes::FakeBound>(r, "Bo1_Block", "Block", "bounds");
    fakes::boundFunctor<fakes::FakeBound>(r, "Bo1_Plane", "Plane", "bounds");
    r.setCurrentPlugin("core");
    return k;
  }();
  json doc = [] {
    json d = fakes::minimalScene();
    d["dimension"] = 2;
    return d;
  }();

  std::vector<Problem> problems() const { return fakes::loadProblems(*kernel, doc); }
  std::unique_ptr<Simulation> load() const {
    try {
      return kernel->loadScene(doc, "scene.json");
    } catch (const InputError& e) {
      ADD_FAILURE() << "the scene does not load:" << listProblems(e.problems());
      return nullptr;
    }
  }
  /// One ShapeA ball at the origin with `extra` keys.
  void ball(const std::string& extra) {
    doc["bodies"] = json::parse(R"([{"shape": {"type": "ShapeA", "radius": 0.5}, "material": "a", "pos": [0, 0])" +
                                (extra.empty() ? std::string() : ", " + extra) + "}]");
  }
};

const std::string kFit2 = "shapes that fit a 2D scene: Disk, FakeWall, Plane, ShapeA, ShapeB, ShapeC";
const std::string kFit3 = "shapes that fit a 3D scene: Block, FakeWall, Plane, ShapeA, ShapeB, ShapeC";

TEST_F(TwoDimensionFixture, SpatialShapeIsRefusedInA2DSceneWithTheShapesThatFit) {
  doc["bodies"] = json::parse(R"([{"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [0, 0]},
                                  {"shape": {"type": "Block", "radius": 0.5}, "pos": [2, 0]}])");
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/bodies/1/shape",
                         {"a Block is a 3D shape and cannot be used in a 2D scene (\"dimension\": 2); " + kFit2}));
  EXPECT_EQ(ps.size(), 1u) << listProblems(ps);
}

TEST_F(TwoDimensionFixture, PlanarShapeIsRefusedInA3DScene) {
  doc["dimension"] = 3;
  doc["bodies"] = json::parse(R"([{"shape": {"type": "Disk", "radius": 0.5}, "pos": [0, 0, 0]}])");
  EXPECT_TRUE(
      hasProblem(problems(), "/bodies/0/shape",
                 {"a Disk is a 2D shape and cannot be used in a 3D scene (\"dimension\": 3, the default); " + kFit3}));
  doc["dimension"] = 2;
  doc["bodies"][0]["pos"] = {0, 0};
  EXPECT_NE(load(), nullptr);
}

TEST_F(TwoDimensionFixture, GeneratorTemplatesAreCheckedToo) {
  doc["bodies"] = json::parse(R"([{"generate": "FakeLine", "n": 3,
                                   "body": {"shape": {"type": "Block", "radius": 0.1}, "material": "a"}}])");
  EXPECT_TRUE(hasProblem(problems(), "/bodies/0/body/shape", {"a Block is a 3D shape", kFit2}));
}

TEST_F(TwoDimensionFixture, AWallNormalToZHasItsOwnMessage) {
  doc["bodies"] = json::parse(R"([{"shape": {"type": "Plane", "axis": 2}, "pos": [0, 0]},
                                  {"shape": {"type": "Plane", "axis": 1}, "pos": [0, 0]}])");
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/bodies/0/shape/axis",
                         {"a Plane with axis 2 (normal to z) cannot be used in a 2D scene",
                          "use axis 0 (normal x) or 1 "
                          "(normal y)"}));
  EXPECT_EQ(ps.size(), 1u) << listProblems(ps);
  doc["dimension"] = 3;
  doc["bodies"][0]["pos"] = {0, 0, 0};
  doc["bodies"][1]["pos"] = {0, 0, 0};
  EXPECT_NE(load(), nullptr);
}

TEST_F(TwoDimensionFixture, OriIsAnAngleAboutZ) {
  doc["bodies"] = json::parse(R"([
      {"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [0, 0], "ori": 1.0},
      {"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [2, 0], "ori": "pi/2"},
      {"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [4, 0], "ori": [0, 0, 0, 2]},
      {"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [6, 0], "ori": [1, 1e-13, -1e-13, 1]}])");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  const auto& o = sim->scene.bodies.ori;
  EXPECT_EQ(o[0].coeffs(), Quaternionr(std::cos(0.5), 0, 0, std::sin(0.5)).coeffs());
  EXPECT_EQ(o[1].w(), std::cos(std::numbers::pi / 4));
  EXPECT_EQ(o[1].z(), std::sin(std::numbers::pi / 4));
  EXPECT_EQ(o[2].coeffs(), Quaternionr(0, 0, 0, 1).coeffs());
  // Rounding below 1e-12 is forgiven and removed: exactly a turn about z.
  EXPECT_EQ(o[3].x(), 0.0);
  EXPECT_EQ(o[3].y(), 0.0);
  EXPECT_DOUBLE_EQ(o[3].w(), std::sqrt(0.5));
  // The filled scene writes the quaternion.
  EXPECT_EQ(sim->resolved["bodies"][0]["ori"], json({std::cos(0.5), 0.0, 0.0, std::sin(0.5)}));
}

TEST_F(TwoDimensionFixture, OriOutOfThePlaneIsRefused) {
  ball(R"("ori": [1, 0.1, 0, 0])");
  EXPECT_TRUE(hasProblem(problems(), "/bodies/0/ori",
                         {"in a 2D scene a body turns about z only", "[w, 0, 0, z]", "x = 0.099503719021"}));
  ball(R"("ori": [1, 0, 2e-12, 0])");
  EXPECT_TRUE(hasProblem(problems(), "/bodies/0/ori", {"y = 2e-12"}));
  ball(R"("ori": "2*nope")");
  EXPECT_TRUE(hasProblem(problems(), "/bodies/0/ori", {"nope"}));
  doc["dimension"] = 3;
  doc["bodies"] = json::parse(R"([{"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [0, 0, 0], "ori": 0.3}])");
  EXPECT_TRUE(hasProblem(problems(), "/bodies/0/ori",
                         {"'ori' must be a quaternion [w, x, y, z] or \"randomOrientation()\" in a 3D scene",
                          "a single angle (about z) is for 2D scenes"}));
}

TEST_F(TwoDimensionFixture, RandomOrientationIsUniformAboutZ) {
  // n angles, 8 bins: with a uniform angle the mean of cos and of sin has standard deviation
  // sqrt(1/(2n)); 5 of them is the tolerance. Chi-square with 7 degrees of freedom: 24.3 is
  // its 99.9 % quantile. The seed is fixed, so the test is deterministic.
#if defined(__SANITIZE_ADDRESS__)
  const int n = 400;
#else
  const int n = 4000;
#endif
  doc["seed"] = 3;
  doc["bodies"] =
      json::array({{{"generate", "FakeLine"},
                    {"n", n},
                    {"spacing", 1},
                    {"body", {{"shape", {{"type", "ShapeA"}, {"radius", 0.1}}}, {"ori", "randomOrientation()"}}}}});
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  ASSERT_EQ(sim->scene.bodies.size(), static_cast<std::size_t>(n));
  double sumCos = 0, sumSin = 0;
  std::array<int, 8> bins{};
  for (const auto& q : sim->scene.bodies.ori) {
    ASSERT_EQ(q.x(), 0.0);
    ASSERT_EQ(q.y(), 0.0);
    ASSERT_NEAR(q.norm(), 1.0, 1e-15);
    double a = 2 * std::atan2(q.z(), q.w());
    if (a < 0) a += 2 * std::numbers::pi;
    sumCos += std::cos(a);
    sumSin += std::sin(a);
    ++bins[std::min<std::size_t>(7, static_cast<std::size_t>(a / (2 * std::numbers::pi) * 8))];
  }
  const double tol = 5 * std::sqrt(0.5 / n);
  EXPECT_LT(std::abs(sumCos / n), tol);
  EXPECT_LT(std::abs(sumSin / n), tol);
  double chi2 = 0;
  for (int b : bins) chi2 += (b - n / 8.0) * (b - n / 8.0) / (n / 8.0);
  EXPECT_LT(chi2, 24.3);
  // 3D scenes keep drawing on SO(3).
  doc["dimension"] = 3;
  auto sim3 = load();
  ASSERT_NE(sim3, nullptr);
  EXPECT_NE(sim3->scene.bodies.ori[0].x(), 0.0);
}

TEST_F(TwoDimensionFixture, AngVelIsTheSpinAboutZ) {
  doc["bodies"] = json::parse(R"([
      {"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [0, 0], "angVel": 3},
      {"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [2, 0], "angVel": "2*2"},
      {"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [4, 0], "angVel": [0, 0, -1]}])");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->scene.bodies.angVel[0], Vector3r(0, 0, 3));
  EXPECT_EQ(sim->scene.bodies.angVel[1], Vector3r(0, 0, 4));
  EXPECT_EQ(sim->scene.bodies.angVel[2], Vector3r(0, 0, -1));
  EXPECT_EQ(sim->resolved["bodies"][0]["angVel"], json({0.0, 0.0, 3.0}));

  ball(R"("angVel": [1, 2])");
  EXPECT_TRUE(
      hasProblem(problems(), "/bodies/0/angVel",
                 {"in a 2D scene 'angVel' is the spin about z: a number (rad/s) or [0, 0, wz], not a 2-vector"}));
  ball(R"("angVel": [1, 0, 2])");
  EXPECT_TRUE(hasProblem(problems(), "/bodies/0/angVel", {"a body spins about z only", "x = 1, y = 0"}));
  doc["dimension"] = 3;
  doc["bodies"] = json::parse(R"([{"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [0, 0, 0], "angVel": 3}])");
  EXPECT_TRUE(hasProblem(problems(), "/bodies/0/angVel", {"'angVel' must be an array of 3 numbers, not an integer"}));
}

TEST_F(TwoDimensionFixture, PositionAndVelocityStayInThePlane) {
  ball(R"("vel": [1, 2, 0])");
  ASSERT_NE(load(), nullptr);
  doc["bodies"][0]["pos"] = {0, 0, 0.25};
  doc["bodies"][0]["vel"] = {1, 2, 3};
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/bodies/0/pos",
                         {"in a 2D scene bodies lie in the plane z = 0: 'pos' must have z = 0 ([x, y] or [x, y, 0]), "
                          "not 0.25"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/0/vel", {"the z translation is blocked and keeps its velocity", "not 3"}));
  // A template's offset too, and the generator's position plus the offset.
  doc["bodies"] = json::parse(R"([{"generate": "FakeLine", "n": 2,
                                   "body": {"shape": {"type": "ShapeA", "radius": 0.1}, "pos": [0, 0, 1]}}])");
  EXPECT_TRUE(hasProblem(problems(), "/bodies/0/body/pos", {"'pos' must have z = 0"}));
}

TEST_F(TwoDimensionFixture, MassAndInertiaOverrideTheShapes) {
  doc["dimension"] = 3;
  // FakeBall: volume r^3, inertia m r^2 (1, 2, 3); density 1000, r = 0.5: m = 125.
  doc["bodies"] = json::parse(R"([
      {"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [0, 0, 0], "mass": 250},
      {"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [2, 0, 0], "inertia": [1, 2, "1+2"]},
      {"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [4, 0, 0], "mass": 7, "inertia": [4, 5, 6]},
      {"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [6, 0, 0]},
      {"shape": {"type": "FakeWall"}, "pos": [0, 0, -1], "fixed": false, "blockedDOFs": "XYZ", "mass": 3}])");
  auto sim = load();
  ASSERT_NE(sim, nullptr);
  const auto& b = sim->scene.bodies;
  EXPECT_EQ(b.mass[0], 250.0);
  // The shape's distribution of mass with the given total: twice the mass, twice the inertia.
  EXPECT_EQ(b.inertia[0], 250 * 0.25 * Vector3r(1, 2, 3));
  EXPECT_EQ(b.mass[1], 125.0);
  EXPECT_EQ(b.inertia[1], Vector3r(1, 2, 3));
  EXPECT_EQ(b.mass[2], 7.0);
  EXPECT_EQ(b.inertia[2], Vector3r(4, 5, 6));
  EXPECT_EQ(b.mass[3], 125.0);
  EXPECT_EQ(b.inertia[3], 125 * 0.25 * Vector3r(1, 2, 3));
  EXPECT_EQ(b.mass[4], 3.0) << "a massless shape may be given a mass (a wall moved by forces)";
  EXPECT_EQ(sim->resolved["bodies"][2]["mass"], 7.0);
  EXPECT_EQ(sim->resolved["bodies"][2]["inertia"], json({4.0, 5.0, 6.0}));
  EXPECT_FALSE(sim->resolved["bodies"][3].contains("mass"));
}

TEST_F(TwoDimensionFixture, BadMassAndInertia) {
  doc["bodies"] = json::parse(R"([
      {"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [0, 0], "mass": 0},
      {"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [2, 0], "inertia": [1, 2]},
      {"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [4, 0], "inertia": [1, -2, 3]},
      {"shape": {"type": "FakeWall"}, "pos": [0, -1], "fixed": false, "mass": 3},
      {"shape": {"type": "ShapeA", "radius": 0.5}, "pos": [6, 0], "mass": "fast"}])");
  const auto ps = problems();
  EXPECT_TRUE(hasProblem(ps, "/bodies/0/mass", {"'mass' must be > 0, not 0"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/1/inertia", {"must be an array of 3 numbers, not an array of 2"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/2/inertia/1", {"each principal moment of 'inertia' must be > 0, not -2"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/3/mass", {"a FakeWall has no inertia of its own", "give 'inertia' too"}));
  EXPECT_TRUE(hasProblem(ps, "/bodies/4/mass", {"fast"}));
}

TEST(TwoDimensionShapes, EveryStagedShapeTypeIsBuiltForTheLists) {
  // The lists of shapes that fit a dimension build each type from its defaults and stand-ins:
  // a type that cannot be built so would silently be missing from both lists.
  Kernel& k = test::stagedKernel();
  Diagnostics diag("scene.json");
  Expression expr;
  ComponentFactory f(k.registry(), diag, expr, 2);
  const auto two = f.shapesFitting(2), three = f.shapesFitting(3);
  auto has = [](const std::vector<std::string>& v, const std::string& n) {
    return std::find(v.begin(), v.end(), n) != v.end();
  };
  for (const auto& name : k.registry().namesOfKind(Kind::Shape))
    EXPECT_TRUE(has(two, name) || has(three, name)) << name << " is in neither list";
  EXPECT_TRUE(has(two, "Sphere") && has(three, "Sphere"));
  EXPECT_TRUE(has(two, "Wall") && has(three, "Wall"));
  if (k.registry().find("Superquadrics") != nullptr) {
    EXPECT_FALSE(has(two, "Superquadrics"));
    EXPECT_TRUE(has(three, "Superquadrics"));
  }
  EXPECT_TRUE(diag.ok()) << "building the types for the lists reports nothing";
}

// With the real plugins: spheres of a 2D box (tests/checkpoint/spheres-2d-box.json).
json box2d() {
  json doc = test::readSourceScene("tests/checkpoint/spheres-2d-box.json");
  doc["engines"].erase(doc["engines"].size() - 1);  // no recorder file
  return doc;
}

TEST(TwoDimensionScene, NothingLeavesThePlane) {
  // Contacts between spheres and with the walls, friction, spin and gravity along -y: z,
  // vz and the x and y components of the spin and of the orientation stay exactly 0.
  auto sim = test::loadScene(box2d(), "plane-2d");
  sim->setup();
#if defined(__SANITIZE_ADDRESS__)
  const int steps = 600;
#else
  const int steps = 4000;
#endif
  std::size_t maxContacts = 0;
  const auto& b = sim->scene.bodies;
  for (int k = 0; k < steps; ++k) {
    sim->step();
    maxContacts = std::max(maxContacts, sim->scene.contacts.size());
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (b.pos[i].z() != 0 || b.vel[i].z() != 0 || b.angVel[i].x() != 0 || b.angVel[i].y() != 0 || b.ori[i].x() != 0 ||
          b.ori[i].y() != 0) {
        FAIL() << "body " << i << " left the plane at step " << sim->scene.iter << ": pos " << b.pos[i].transpose()
               << ", vel " << b.vel[i].transpose() << ", angVel " << b.angVel[i].transpose() << ", ori "
               << b.ori[i].coeffs().transpose();
      }
    }
  }
  EXPECT_GT(maxContacts, 20u) << "the test needs contacts";
  // The grains moved and turned in the plane.
  double spin = 0;
  for (std::size_t i = 4; i < b.size(); ++i) spin += std::abs(b.angVel[i].z());
  EXPECT_GT(spin, 0);
}

TEST(TwoDimensionScene, MassAndInertiaSurviveACheckpoint) {
  json doc = box2d();
  doc["bodies"].push_back(json::parse(R"({"shape": {"type": "Sphere", "radius": 0.004}, "material": "grain",
                                           "pos": [0.09, 0.15], "mass": 0.01, "inertia": [1e-7, 2e-7, 3e-7]})"));
  doc["bodies"].push_back(json::parse(R"({"shape": {"type": "Sphere", "radius": 0.004}, "material": "grain",
                                           "pos": [0.11, 0.15], "mass": 0.02})"));
  auto sim = test::loadScene(doc, "mass-2d");
  const std::size_t a = sim->scene.bodies.size() - 2, c = a + 1;
  const double ownMass = 2650 * 4.0 / 3.0 * std::numbers::pi * std::pow(0.004, 3);
  EXPECT_EQ(sim->scene.bodies.mass[a], 0.01);
  EXPECT_EQ(sim->scene.bodies.inertia[a], Vector3r(1e-7, 2e-7, 3e-7));
  EXPECT_EQ(sim->scene.bodies.mass[c], 0.02);
  // The sphere's 2/5 m r^2 with the given mass; tolerance: a few roundings (1e-14 relative).
  const double expected = 0.4 * 0.02 * 0.004 * 0.004;
  EXPECT_NEAR(sim->scene.bodies.inertia[c].z(), expected, 1e-14 * expected);
  EXPECT_GT(std::abs(ownMass - 0.02), 0.01) << "the given mass differs from the sphere's own";
  sim->maxSteps = 50;
  sim->run();
  const json ck = CheckpointFile::decode(CheckpointFile::encode(*sim), "state.sdck");
  auto back = test::stagedKernel().resume(ck, "state.sdck");
  ASSERT_EQ(back->scene.bodies.size(), sim->scene.bodies.size());
  EXPECT_EQ(back->scene.dimension, 2);
  for (std::size_t i : {a, c}) {
    EXPECT_EQ(back->scene.bodies.mass[i], sim->scene.bodies.mass[i]);
    EXPECT_EQ(back->scene.bodies.inertia[i], sim->scene.bodies.inertia[i]);
  }
}

}  // namespace
}  // namespace sudodem

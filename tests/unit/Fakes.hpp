// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Fake component types for the kernel's unit tests: they are registered straight into a
// Kernel's registry, so the scene loader, the factory and the dispatcher can be tested
// without any real plugin.

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "sudodem/Engine.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/Generator.hpp"
#include "sudodem/Material.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/PeriodicEngine.hpp"
#include "sudodem/Shape.hpp"
#include "sudodem/kernel/Diagnostics.hpp"
#include "sudodem/kernel/Kernel.hpp"

namespace sudodem::fakes {

using nlohmann::json;

/// A shape of size `radius`: volume r^3, principal inertia m r^2 (1, 2, 3).
class FakeBall : public Shape {
 public:
  explicit FakeBall(const Params& p) : Shape(p), radius(p.real("radius")) {}
  static Schema schema() {
    Schema s = Component::baseSchema();
    s.real("radius", 0, "size of the fake shape").required().min(0, true).units("m");
    return s;
  }
  Real radius;
  Real volume() const override { return radius * radius * radius; }
  MassProperties massProperties(Real density) const override {
    MassProperties mp;
    mp.mass = density * volume();
    mp.inertia = mp.mass * radius * radius * Vector3r(1, 2, 3);
    return mp;
  }
  Real boundingRadius() const override { return radius; }
};

/// A massless, unbounded shape that is fixed by default (like a wall).
class FakeWall : public Shape {
 public:
  explicit FakeWall(const Params& p) : Shape(p) {}
  static Schema schema() { return Component::baseSchema(); }
  Real volume() const override { return 0; }
  MassProperties massProperties(Real) const override { return {}; }
  bool fixedByDefault() const override { return true; }
  Real boundingRadius() const override { return std::numeric_limits<Real>::infinity(); }
};

class FakeMat : public Material {
 public:
  explicit FakeMat(const Params& p) : Material(p), stiffness(p.real("stiffness")) {}
  static Schema schema() {
    Schema s = Material::baseSchema();
    s.real("stiffness", 1e5, "a stiffness nobody uses").min(0).units("N/m");
    return s;
  }
  Real stiffness;
};

class FakeBound : public BoundFunctor {
 public:
  explicit FakeBound(const Params& p) : BoundFunctor(p) {}
  static Schema schema() { return Component::baseSchema(); }
  void go(Scene& scene, BodyId id) const override {
    const auto i = static_cast<std::size_t>(id);
    const Real r = scene.bodies.shape[i]->boundingRadius();
    scene.bodies.aabbMin[i] = scene.bodies.pos[i] - Vector3r::Constant(r);
    scene.bodies.aabbMax[i] = scene.bodies.pos[i] + Vector3r::Constant(r);
  }
};

/// Geometry that remembers which shape types the Ig2 functor saw as body 1 and body 2.
class FakeGeom : public IGeom {
 public:
  std::string first, second;
  int updates = 0;
};

/// Physics that remembers the materials the Ip2 functor was given, in its order.
class FakePhys : public IPhys {
 public:
  std::string mat1, mat2;
};

/// Ig2: two bodies touch when their centres are closer than the sum of their bounding radii.
class FakeIg2 : public GeomFunctor {
 public:
  explicit FakeIg2(const Params& p) : GeomFunctor(p) {}
  static Schema schema() { return Component::baseSchema(); }
  bool go(const Scene& scene, Contact& c) const override {
    const auto& b = scene.bodies;
    const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
    const Vector3r d = b.pos[i2] - b.pos[i1];
    const Real overlap = b.shape[i1]->boundingRadius() + b.shape[i2]->boundingRadius() - d.norm();
    if (!(overlap > 0)) return false;
    if (!c.geom) c.geom = std::make_unique<FakeGeom>();
    auto& g = static_cast<FakeGeom&>(*c.geom);
    g.first = b.shape[i1]->typeName;
    g.second = b.shape[i2]->typeName;
    ++g.updates;
    g.normal = d.normalized();
    g.penetrationDepth = overlap;
    g.contactPoint = b.pos[i1] + g.normal * (b.shape[i1]->boundingRadius() - overlap / 2);
    return true;
  }
};

/// Ip2: constant normal stiffness `kn`.
class FakeIp2 : public PhysFunctor {
 public:
  explicit FakeIp2(const Params& p) : PhysFunctor(p), kn(p.real("kn")) {}
  static Schema schema() {
    Schema s = Component::baseSchema();
    s.real("kn", 1000, "normal stiffness of every contact").min(0).units("N/m");
    return s;
  }
  Real kn;
  void go(const Scene&, const Material& m1, const Material& m2, Contact& c) const override {
    auto phys = std::make_unique<FakePhys>();
    phys->kn = kn;
    phys->mat1 = m1.typeName + ":" + m1.label;
    phys->mat2 = m2.typeName + ":" + m2.label;
    c.phys = std::move(phys);
  }
};

/// Law: force on body 1 = -kn * overlap * normal; torques (1, 2, 3) * overlap on body 1 and
/// (-3, -2, -1) * overlap on body 2. Ends the contact when the overlap exceeds maxOverlap.
class FakeLaw : public LawFunctor {
 public:
  explicit FakeLaw(const Params& p) : LawFunctor(p), maxOverlap(p.real("maxOverlap")) {}
  static Schema schema() {
    Schema s = Component::baseSchema();
    s.real("maxOverlap", 1e9, "the law drops contacts that overlap more than this").min(0).units("m");
    return s;
  }
  Real maxOverlap;
  bool go(const Scene&, Contact& c) const override {
    const Real delta = c.geom->penetrationDepth;
    if (delta > maxOverlap) return false;
    IPhys& p = *c.phys;
    p.force = -p.kn * delta * c.geom->normal;
    p.torque1 = delta * Vector3r(1, 2, 3);
    p.torque2 = delta * Vector3r(-3, -2, -1);
    p.normalForce = p.force;
    return true;
  }
};

/// Counts its runs and remembers at which iterations it ran; can stop the run.
class CountingEngine : public Engine {
 public:
  explicit CountingEngine(const Params& p)
      : Engine(p), stopAt(p.integer("stopAt")), failSetup(p.boolean("failSetup")) {}
  static Schema schema() {
    Schema s = Engine::baseSchema();
    s.integer("stopAt", -1, "request a stop at this iteration (-1: never)").min(-1);
    s.boolean("failSetup", false, "setup() throws an InputError about /stopAt");
    return s;
  }
  long long stopAt;
  bool failSetup;
  std::vector<long long> iters;
  int setups = 0, finishes = 0;
  void setup(Scene&) override {
    ++setups;
    if (failSetup) throw InputError("", "/stopAt", "cannot set up");
  }
  void run(Scene& scene) override {
    iters.push_back(scene.iter);
    if (scene.iter == stopAt) scene.stopRequested = true;
  }
  void finish(Scene&) override { ++finishes; }
};

class FakeResetter : public Engine {
 public:
  explicit FakeResetter(const Params& p) : Engine(p) {}
  static Schema schema() { return Engine::baseSchema(); }
  void run(Scene& scene) override {
    for (auto& f : scene.bodies.force) f.setZero();
    for (auto& t : scene.bodies.torque) t.setZero();
  }
};

/// A periodic engine that remembers at which iterations it was activated.
class FakePeriodic : public PeriodicEngine {
 public:
  explicit FakePeriodic(const Params& p) : PeriodicEngine(p) {}
  static Schema schema() { return PeriodicEngine::baseSchema(); }
  std::vector<long long> iters;
  void run(Scene& scene) override { iters.push_back(scene.iter); }
};

/// Has a 'verletDist' and a list of bound functors, like a collider (does nothing).
class FakeCollider : public Engine {
 public:
  explicit FakeCollider(const Params& p) : Engine(p), verletDist(p.real("verletDist")) {}
  static Schema schema() {
    Schema s = Engine::baseSchema();
    s.real("verletDist", 0.05, "margin added to the bounds").min(0).units("m");
    s.components("bounders", Kind::BoundFunctor, "bound functors");
    return s;
  }
  Real verletDist;
  void run(Scene&) override {}
};

/// One parameter of every kind, for the schema and factory tests.
class FakeEngine : public Engine {
 public:
  explicit FakeEngine(const Params& p) : Engine(p), params(p) {
    if (p.boolean("explode")) throw std::invalid_argument("'explode' was set");
    if (p.boolean("complain")) throw InputError("", "/gain", "the gain does not suit me");
    if (p.boolean("badTag")) throw ParamError("/tags/1", "the second tag is not a word");
  }
  static Schema schema() {
    Schema s = Engine::baseSchema();
    s.real("gain", 0.5, "a ratio").range(0, 1);
    s.integer("count", 3, "a positive count").min(1);
    s.real("stiff", 2.5, "a strictly positive number").min(0, true).units("N/m");
    s.real("cap", 1, "a number at most 10").max(10);
    s.string("mode", "fast", "how to run").choices({"fast", "slow", "careful"});
    s.boolean("on", true, "a switch");
    s.vector3("gravity", {0, 0, -9.81}, "a vector").units("m/s^2");
    s.add("offset", ParamType::Vector2, json::array({1.0, 2.0}), "a 2-vector");
    s.add("ori", ParamType::Quaternion, json::array({1.0, 0.0, 0.0, 0.0}), "a quaternion w, x, y, z");
    s.strings("tags", {}, "some words");
    s.json("extra", nullptr, "anything");
    s.add("size", ParamType::Float, nullptr, "a required size").required();
    s.boolean("explode", false, "the constructor throws std::invalid_argument");
    s.boolean("complain", false, "the constructor throws an InputError about /gain");
    s.boolean("badTag", false, "the constructor throws a ParamError about /tags/1");
    return s;
  }
  Params params;
  void run(Scene&) override {}
};

/// Emits n bodies along x (spacing apart) with the variable i; may retract the odd ones.
class FakeLine : public Generator {
 public:
  explicit FakeLine(const Params& p)
      : Generator(p), n(p.integer("n")), spacing(p.real("spacing")), retractOdd(p.boolean("retractOdd")) {}
  static Schema schema() {
    Schema s = Component::baseSchema();
    s.integer("n", 1, "how many bodies").min(0);
    s.real("spacing", 1, "distance between bodies").units("m");
    s.boolean("retractOdd", false, "retract every body with an odd index");
    return s;
  }
  long long n;
  Real spacing;
  bool retractOdd;
  void generate(GeneratorContext& ctx) const override {
    for (long long i = 0; i < n; ++i) {
      ctx.emit(Vector3r(static_cast<Real>(i) * spacing, 0, 0), {{"i", static_cast<double>(i)}});
      if (retractOdd && i % 2 == 1) ctx.retractLast();
    }
  }
};

/// Shapes A, B, C (C stands in for A), a wall; materials MatA, MatB (stands in for MatA),
/// MatC; bound functors; the geometry/physics types GeomX, GeomY, PhysX, PhysY (PhysY stands
/// in for PhysX); engines and a generator. No Ig2/Ip2/Law functors.
inline void registerFakes(Registrar& r) {
  r.component<FakeBall>(Kind::Shape, "ShapeA", "fake shape A");
  r.component<FakeBall>(Kind::Shape, "ShapeB", "fake shape B");
  r.component<FakeBall>(Kind::Shape, "ShapeC", "fake shape C, a kind of A", {"ShapeA"});
  r.component<FakeWall>(Kind::Shape, "FakeWall", "fake wall, fixed by default");
  r.component<FakeMat>(Kind::Material, "MatA", "fake material A");
  r.component<FakeMat>(Kind::Material, "MatB", "fake material B, a kind of A", {"MatA"});
  r.component<FakeMat>(Kind::Material, "MatC", "fake material C");
  r.boundFunctor<FakeBound>("Bo1_A", "ShapeA", "bounds of A (and C)");
  r.boundFunctor<FakeBound>("Bo1_B", "ShapeB", "bounds of B");
  r.boundFunctor<FakeBound>("Bo1_Wall", "FakeWall", "bounds of the wall");
  r.declareType("GeomX", {});
  r.declareType("GeomY", {});
  r.declareType("PhysX", {});
  r.declareType("PhysY", {"PhysX"});
  r.component<CountingEngine>(Kind::Engine, "CountingEngine", "counts its runs");
  r.component<FakeResetter>(Kind::Engine, "FakeResetter", "zeroes forces and torques");
  r.component<FakePeriodic>(Kind::Engine, "FakePeriodic", "a periodic engine");
  r.component<FakeCollider>(Kind::Engine, "FakeCollider", "a collider that does nothing");
  r.component<FakeEngine>(Kind::Engine, "FakeEngine", "one parameter of every kind");
  r.component<FakeLine>(Kind::Generator, "FakeLine", "bodies in a line");
}

inline void addIg2(Registrar& r, const std::string& name, const std::string& s1, const std::string& s2,
                   const std::string& produces = "GeomX") {
  r.geomFunctor<FakeIg2>(name, s1, s2, produces, "fake Ig2");
}
inline void addIp2(Registrar& r, const std::string& name, const std::string& m1, const std::string& m2,
                   const std::string& produces = "PhysX") {
  r.physFunctor<FakeIp2>(name, m1, m2, produces, "fake Ip2");
}
inline void addLaw(Registrar& r, const std::string& name, const std::string& geom, const std::string& phys) {
  r.lawFunctor<FakeLaw>(name, geom, phys, "fake law");
}

/// Ig2 for (A, A) and (wall, A), Ip2 for (MatA, MatA), the law for (GeomX, PhysX).
inline void registerStandardFunctors(Registrar& r) {
  addIg2(r, "Ig2_A_A", "ShapeA", "ShapeA");
  addIg2(r, "Ig2_Wall_A", "FakeWall", "ShapeA");
  addIp2(r, "Ip2_A_A", "MatA", "MatA");
  addLaw(r, "Law_X_X", "GeomX", "PhysX");
}

/// A kernel with the fakes registered under the plugin name "fakes".
inline std::unique_ptr<Kernel> fakeKernel(bool standardFunctors = true) {
  auto k = std::make_unique<Kernel>();
  k->registry().setCurrentPlugin("fakes");
  registerFakes(k->registry());
  if (standardFunctors) registerStandardFunctors(k->registry());
  k->registry().setCurrentPlugin("core");
  return k;
}

/// The smallest valid scene: one MatA material labelled "a", no bodies, no engines.
inline json minimalScene() {
  return json::parse(R"({
    "sudodem": 1,
    "dt": 0.001,
    "materials": [{"type": "MatA", "label": "a", "density": 1000}],
    "bodies": [],
    "engines": [],
    "run": {"iterations": 1}
  })");
}

/// The problems of loading `doc` (empty if it loads).
inline std::vector<Problem> loadProblems(const Kernel& k, const json& doc) {
  try {
    k.loadScene(doc, "scene.json");
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

inline std::string listProblems(const std::vector<Problem>& ps) {
  std::string s;
  for (const auto& p : ps) s += "\n  [" + p.pointer + "] " + p.message;
  return ps.empty() ? std::string("\n  (no problems)") : s;
}

/// Whether some problem has exactly `pointer` and contains every fragment.
inline ::testing::AssertionResult hasProblem(const std::vector<Problem>& ps, const std::string& pointer,
                                             std::initializer_list<std::string> fragments) {
  for (const auto& p : ps) {
    if (p.pointer != pointer) continue;
    bool all = true;
    for (const auto& f : fragments) all = all && p.message.find(f) != std::string::npos;
    if (all) return ::testing::AssertionSuccess();
  }
  std::string want;
  for (const auto& f : fragments) want += " \"" + f + "\"";
  return ::testing::AssertionFailure() << "no problem at '" << pointer << "' containing" << want
                                       << "; the problems were:" << listProblems(ps);
}

/// *p, or a test failure (an exception gtest reports) instead of a crash when p is null.
template <class T>
T& deref(T* p) {
  if (p == nullptr) throw std::runtime_error("unexpected null pointer");
  return *p;
}
template <class T>
T& deref(const std::shared_ptr<T>& p) {
  return deref(p.get());
}

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

}  // namespace sudodem::fakes

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Fake component types for the kernel's unit tests: they are registered straight into a
// Kernel's registry, so the scene loader, the factory and the dispatcher can be tested
// without any real plugin.

#include <gtest/gtest.h>

#include <atomic>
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
#include "sudodem/Registrar.hpp"
#include "sudodem/Shape.hpp"
#include "sudodem/kernel/Diagnostics.hpp"
#include "sudodem/kernel/Kernel.hpp"

namespace sudodem::fakes {

using nlohmann::json;

/// A shape of size `radius`: volume r^3, principal inertia m r^2 (1, 2, 3).
class FakeBall : public Shape {
 public:
  static void declare(Declaration<FakeBall>& d) {
    d.real("radius", &FakeBall::radius, 0, "size of the fake shape").required().min(0, true).units("m");
  }
  Real radius = 0;
  Real volume() const override { return radius * radius * radius; }
  MassProperties massProperties(Real density) const override {
    MassProperties mp;
    mp.mass = density * volume();
    mp.inertia = mp.mass * radius * radius * Vector3r(1, 2, 3);
    return mp;
  }
  Real boundingRadius() const override { return radius; }
  /// The kernel's tests load fake bodies into scenes of both dimensions.
  bool fitsDimension(int) const override { return true; }
};

/// A massless, unbounded shape that is fixed by default (like a wall).
class FakeWall : public Shape {
 public:
  Real volume() const override { return 0; }
  MassProperties massProperties(Real) const override { return {}; }
  bool fixedByDefault() const override { return true; }
  Real boundingRadius() const override { return std::numeric_limits<Real>::infinity(); }
  bool fitsDimension(int) const override { return true; }
};

class FakeMat : public Material {
 public:
  static void declare(Declaration<FakeMat>& d) {
    d.real("stiffness", &FakeMat::stiffness, 1e5, "a stiffness nobody uses").min(0).units("N/m");
  }
  Real stiffness = 1e5;
};

class FakeBound : public BoundFunctor {
 public:
  void invoke(Scene& scene, BodyId id) const override {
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
  std::unique_ptr<IGeom> newGeom() const override { return std::make_unique<FakeGeom>(); }
  bool invoke(const Scene& scene, Contact& c) const override {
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
  static void declare(Declaration<FakeIp2>& d) {
    d.real("kn", &FakeIp2::kn, 1000, "normal stiffness of every contact").min(0).units("N/m");
  }
  Real kn = 1000;
  std::unique_ptr<IPhys> newPhys() const override { return std::make_unique<FakePhys>(); }
  void invoke(const Scene&, const Material& m1, const Material& m2, Contact& c) const override {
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
  static void declare(Declaration<FakeLaw>& d) {
    d.real("maxOverlap", &FakeLaw::maxOverlap, 1e9, "the law drops contacts that overlap more than this")
        .min(0)
        .units("m");
  }
  Real maxOverlap = 1e9;
  bool invoke(const Scene&, Contact& c) const override {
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

/// FakeIg2 with a fused step for FakeLaw (GeomFunctor::fuse): the two invoke()s in one call,
/// counted in `calls`, so a test sees whether the kernel took it.
class FakeFusedIg2 : public FakeIg2 {
 public:
  static inline std::atomic<long long> calls{0};
  FusedContactStep fuse(const LawFunctor& law) const override {
    if (dynamic_cast<const FakeLaw*>(&law) == nullptr) return nullptr;
    return [](const Scene& scene, Contact& c, const GeomFunctor& ig2, const LawFunctor& l) {
      ++calls;
      if (!ig2.invoke(scene, c)) return FusedOutcome::Apart;
      if (!c.phys) return FusedOutcome::NeedsPhysics;
      return l.invoke(scene, c) ? FusedOutcome::Kept : FusedOutcome::Ended;
    };
  }
};

/// Counts its runs and remembers at which iterations it ran; can stop the run.
class CountingEngine : public Engine {
 public:
  static void declare(Declaration<CountingEngine>& d) {
    d.integer("stopAt", &CountingEngine::stopAt, -1, "request a stop at this iteration (-1: never)").min(-1);
    d.boolean("failSetup", &CountingEngine::failSetup, false, "setup() throws an InputError about /stopAt");
  }
  long long stopAt = -1;
  bool failSetup = false;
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
  void run(Scene& scene) override {
    for (auto& f : scene.bodies.force) f.setZero();
    for (auto& t : scene.bodies.torque) t.setZero();
  }
};

/// A periodic engine that remembers at which iterations it was activated.
class FakePeriodic : public PeriodicEngine {
 public:
  std::vector<long long> iters;
  void run(Scene& scene) override { iters.push_back(scene.iter); }
};

/// Has a 'verletDist' and a list of bound functors, like a collider (does nothing).
class FakeCollider : public Engine {
 public:
  static void declare(Declaration<FakeCollider>& d) {
    d.real("verletDist", &FakeCollider::verletDist, 0.05, "margin added to the bounds").min(0).units("m");
    d.components("bounders", &FakeCollider::bounders, Kind::BoundFunctor, "bound functors");
  }
  Real verletDist = 0.05;
  std::vector<std::shared_ptr<BoundFunctor>> bounders;
  void run(Scene&) override {}
};

/// One parameter of every kind, for the schema and factory tests.
class FakeEngine : public Engine {
 public:
  static void declare(Declaration<FakeEngine>& d) {
    d.real("gain", &FakeEngine::gain, 0.5, "a ratio").range(0, 1);
    d.integer("count", &FakeEngine::count, 3, "a positive count").min(1);
    d.real("stiff", &FakeEngine::stiff, 2.5, "a strictly positive number").min(0, true).units("N/m");
    d.real("cap", &FakeEngine::cap, 1, "a number at most 10").max(10);
    d.choice("mode", &FakeEngine::mode,
             std::vector<std::pair<std::string, int>>{{"fast", 0}, {"slow", 1}, {"careful", 2}}, "fast", "how to run");
    d.boolean("on", &FakeEngine::on, true, "a switch");
    d.vector3("gravity", &FakeEngine::gravity, {0, 0, -9.81}, "a vector").units("m/s^2");
    d.vector2("offset", &FakeEngine::offset, {1.0, 2.0}, "a 2-vector");
    d.quaternion("ori", &FakeEngine::ori, {1.0, 0.0, 0.0, 0.0}, "a quaternion w, x, y, z");
    d.strings("tags", &FakeEngine::tags, {}, "some words");
    d.json("extra", &FakeEngine::extra, nullptr, "anything");
    d.real("size", &FakeEngine::size, 0, "a required size").required();
    d.boolean("explode", &FakeEngine::explode, false, "configure() throws std::invalid_argument");
    d.boolean("complain", &FakeEngine::complain, false, "configure() throws an InputError about /gain");
    d.boolean("badTag", &FakeEngine::badTag, false, "configure() throws a ParamError about /tags/1");
  }
  void configure() override {
    if (explode) throw std::invalid_argument("'explode' was set");
    if (complain) throw InputError("", "/gain", "the gain does not suit me");
    if (badTag) throw ParamError("/tags/1", "the second tag is not a word");
  }
  Real gain = 0.5, stiff = 2.5, cap = 1, size = 0;
  long long count = 3;
  int mode = 0;
  bool on = true, explode = false, complain = false, badTag = false;
  Vector3r gravity = Vector3r::Zero();
  Vector2r offset = Vector2r::Zero();
  Quaternionr ori = Quaternionr::Identity();
  std::vector<std::string> tags;
  json extra;
  /// The validated parameters the factory passed (set by the registration's factory).
  Params params;
  void run(Scene&) override {}
};

/// Emits n bodies along x (spacing apart) with the variable i; may retract the odd ones.
class FakeLine : public Generator {
 public:
  static void declare(Declaration<FakeLine>& d) {
    d.integer("n", &FakeLine::n, 1, "how many bodies").min(0);
    d.real("spacing", &FakeLine::spacing, 1, "distance between bodies").units("m");
    d.boolean("retractOdd", &FakeLine::retractOdd, false, "retract every body with an odd index");
  }
  long long n = 1;
  Real spacing = 1;
  bool retractOdd = false;
  long long plannedBodies(int) const override { return retractOdd ? -1 : n; }
  void generate(GeneratorContext& ctx) const override {
    for (long long i = 0; i < n; ++i) {
      ctx.emit(Vector3r(static_cast<Real>(i) * spacing, 0, 0), {{"i", static_cast<double>(i)}});
      if (retractOdd && i % 2 == 1) ctx.retractLast();
    }
  }
};

/// Test-only registration of a C++ type under any name with string dispatch types (the
/// fakes stand in for many types; plugins register with Registrar::add<T>()).
template <class T>
void component(Registrar& r, Kind kind, std::string name, std::string doc, std::vector<std::string> bases = {},
               std::vector<std::string> dispatch = {}, std::string produces = "") {
  TypeInfo t;
  t.kind = kind;
  t.name = std::move(name);
  t.doc = std::move(doc);
  t.schema = declarationOf<T>().schema();
  t.factory = [](const Params& p) -> std::shared_ptr<Component> {
    auto c = construct<T>(p);
    if constexpr (requires { c->params; }) c->params = p;
    return c;
  };
  t.bases = std::move(bases);
  t.dispatchTypes = std::move(dispatch);
  t.produces = std::move(produces);
  r.add(std::move(t));
}
template <class T>
void boundFunctor(Registrar& r, std::string name, std::string shape, std::string doc) {
  component<T>(r, Kind::BoundFunctor, std::move(name), std::move(doc), {}, {std::move(shape)});
}
template <class T>
void geomFunctor(Registrar& r, std::string name, std::string s1, std::string s2, std::string geom, std::string doc) {
  component<T>(r, Kind::GeomFunctor, std::move(name), std::move(doc), {}, {std::move(s1), std::move(s2)},
               std::move(geom));
}
template <class T>
void physFunctor(Registrar& r, std::string name, std::string m1, std::string m2, std::string phys, std::string doc) {
  component<T>(r, Kind::PhysFunctor, std::move(name), std::move(doc), {}, {std::move(m1), std::move(m2)},
               std::move(phys));
}
template <class T>
void lawFunctor(Registrar& r, std::string name, std::string geom, std::string phys, std::string doc) {
  component<T>(r, Kind::LawFunctor, std::move(name), std::move(doc), {}, {std::move(geom), std::move(phys)});
}

/// Shapes A, B, C (C stands in for A), a wall; materials MatA, MatB (stands in for MatA),
/// MatC; bound functors; the geometry/physics types GeomX, GeomY, PhysX, PhysY (PhysY stands
/// in for PhysX); engines and a generator. No Ig2/Ip2/Law functors.
inline void registerFakes(Registrar& r) {
  component<FakeBall>(r, Kind::Shape, "ShapeA", "fake shape A");
  component<FakeBall>(r, Kind::Shape, "ShapeB", "fake shape B");
  component<FakeBall>(r, Kind::Shape, "ShapeC", "fake shape C, a kind of A", {"ShapeA"});
  component<FakeWall>(r, Kind::Shape, "FakeWall", "fake wall, fixed by default");
  component<FakeMat>(r, Kind::Material, "MatA", "fake material A");
  component<FakeMat>(r, Kind::Material, "MatB", "fake material B, a kind of A", {"MatA"});
  component<FakeMat>(r, Kind::Material, "MatC", "fake material C");
  boundFunctor<FakeBound>(r, "Bo1_A", "ShapeA", "bounds of A (and C)");
  boundFunctor<FakeBound>(r, "Bo1_B", "ShapeB", "bounds of B");
  boundFunctor<FakeBound>(r, "Bo1_Wall", "FakeWall", "bounds of the wall");
  r.declareType("GeomX", {});
  r.declareType("GeomY", {});
  r.declareType("PhysX", {});
  r.declareType("PhysY", {"PhysX"});
  component<CountingEngine>(r, Kind::Engine, "CountingEngine", "counts its runs");
  component<FakeResetter>(r, Kind::Engine, "FakeResetter", "zeroes forces and torques");
  component<FakePeriodic>(r, Kind::Engine, "FakePeriodic", "a periodic engine");
  component<FakeCollider>(r, Kind::Engine, "FakeCollider", "a collider that does nothing");
  component<FakeEngine>(r, Kind::Engine, "FakeEngine", "one parameter of every kind");
  component<FakeLine>(r, Kind::Generator, "FakeLine", "bodies in a line");
}

inline void addIg2(Registrar& r, const std::string& name, const std::string& s1, const std::string& s2,
                   const std::string& produces = "GeomX") {
  geomFunctor<FakeIg2>(r, name, s1, s2, produces, "fake Ig2");
}
inline void addIp2(Registrar& r, const std::string& name, const std::string& m1, const std::string& m2,
                   const std::string& produces = "PhysX") {
  physFunctor<FakeIp2>(r, name, m1, m2, produces, "fake Ip2");
}
inline void addLaw(Registrar& r, const std::string& name, const std::string& geom, const std::string& phys) {
  lawFunctor<FakeLaw>(r, name, geom, phys, "fake law");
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

// SPDX-License-Identifier: GPL-3.0-or-later
// sudodem-conformance: the tests every plugin gets for free (GoogleTest).
//   sudodem-conformance --plugin libsudodem_<name>.so [--plugin-path DIR]... [--samples FILE] [gtest flags]
// For every type the plugin registers: documented parameters, valid defaults, a schema
// round trip. For every Ig2 it registers, paired with each law that takes its geometry:
// body-order symmetry, no force without overlap, no energy gained in a closed elastic
// load-unload and shear cycle. CMake: sudodem_add_conformance_tests(<plugin target>).

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "ConformanceHarness.hpp"
#include "ContactProbe.hpp"
#include "sudodem/kernel/Diagnostics.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace sudodem;
using namespace sudodem::conformance;

namespace {

constexpr int kExitInput = 2;

class Check : public testing::Test {
 public:
  explicit Check(std::function<void()> body) : body_(std::move(body)) {}
  void TestBody() override { body_(); }

 private:
  std::function<void()> body_;
};

void add(const std::string& suite, const std::string& name, std::function<void()> body) {
  testing::RegisterTest(suite.c_str(), name.c_str(), nullptr, nullptr, __FILE__, __LINE__,
                        [body]() -> testing::Test* { return new Check(body); });
}

bool isNumeric(ParamType t) { return t == ParamType::Float || t == ParamType::Int; }

// ---- every type ---------------------------------------------------------------------

void documented(const TypeInfo& t) {
  EXPECT_FALSE(t.doc.empty()) << t.name << " has no doc string";
  for (const auto& p : t.schema.params()) {
    EXPECT_FALSE(p.doc.empty()) << t.name << "." << p.name << " has no doc string";
  }
}

void defaultsValid(const ConformanceHarness& h, const TypeInfo& t) {
  for (const auto& p : t.schema.params()) {
    if (p.required) {
      EXPECT_TRUE(h.hasSample(t.name) && h.spec(t.name).contains(p.name))
          << t.name << "." << p.name << " is required: give it a value in the samples file ({\"samples\": {\"" << t.name
          << "\": {\"" << p.name << "\": ...}}})";
      continue;
    }
    const json& d = p.defaultValue;
    if (isNumeric(p.type) && d.is_number()) {
      const double v = d.get<double>();
      if (p.min) {
        EXPECT_TRUE(p.minExclusive ? v > *p.min : v >= *p.min)
            << t.name << "." << p.name << ": default " << v << " is below its minimum " << *p.min;
      }
      if (p.max) {
        EXPECT_LE(v, *p.max) << t.name << "." << p.name << ": default above its maximum";
      }
    }
    if (p.type == ParamType::String && !p.choices.empty() && d.is_string()) {
      EXPECT_NE(std::find(p.choices.begin(), p.choices.end(), d.get<std::string>()), p.choices.end())
          << t.name << "." << p.name << ": default '" << d.get<std::string>() << "' is not one of its choices";
    }
  }
  std::string problems;
  EXPECT_NE(h.build(t.kind, h.spec(t.name), nullptr, &problems), nullptr)
      << t.name << " cannot be built from its defaults and sample:\n"
      << problems;
}

void roundTrip(const ConformanceHarness& h, const TypeInfo& t) {
  json first, second;
  std::string problems;
  ASSERT_NE(h.build(t.kind, h.spec(t.name), &first, &problems), nullptr) << problems;
  // The resolved parameters, written out and read back, must resolve to themselves.
  const json text = json::parse(first.dump());
  ASSERT_NE(h.build(t.kind, text, &second, &problems), nullptr)
      << t.name << ": its own resolved parameters are refused:\n"
      << problems << "resolved: " << first.dump();
  EXPECT_EQ(first, second) << t.name << ": resolved parameters change in a round trip";
  for (const auto& p : t.schema.params()) {
    EXPECT_TRUE(first.contains(p.name)) << t.name << "." << p.name << " is missing from the resolved parameters";
  }
}

// ---- Ig2 ----------------------------------------------------------------------------

struct Built {
  std::shared_ptr<Component> ig2, ip2, law;
  std::unique_ptr<ContactProbe> probe;
  std::string why;
};

Built buildChain(const ConformanceHarness& h, const TypeInfo& ig2, const ConformanceHarness::Chain& chain) {
  Built b;
  std::string problems;
  b.ig2 = h.build(Kind::GeomFunctor, h.spec(ig2.name), nullptr, &problems);
  b.ip2 = h.build(Kind::PhysFunctor, h.spec(chain.ip2->name), nullptr, &problems);
  b.law = h.build(Kind::LawFunctor, h.spec(chain.law->name), nullptr, &problems);
  auto s1 = std::dynamic_pointer_cast<Shape>(
      h.build(Kind::Shape, h.spec(h.concrete(Kind::Shape, ig2.dispatchTypes[0])), nullptr, &problems));
  auto s2 = std::dynamic_pointer_cast<Shape>(
      h.build(Kind::Shape, h.spec(h.concrete(Kind::Shape, ig2.dispatchTypes[1])), nullptr, &problems));
  auto m1 = std::dynamic_pointer_cast<Material>(
      h.build(Kind::Material, h.spec(h.concrete(Kind::Material, chain.ip2->dispatchTypes[0])), nullptr, &problems));
  auto m2 = std::dynamic_pointer_cast<Material>(
      h.build(Kind::Material, h.spec(h.concrete(Kind::Material, chain.ip2->dispatchTypes[1])), nullptr, &problems));
  if (!b.ig2 || !b.ip2 || !b.law || !s1 || !s2 || !m1 || !m2) {
    b.why = "cannot build the sample bodies and functors:\n" + problems;
    return b;
  }
  b.probe = std::make_unique<ContactProbe>(s1, m1, s2, m2, static_cast<const GeomFunctor&>(*b.ig2),
                                           static_cast<const PhysFunctor&>(*b.ip2), false,
                                           static_cast<const LawFunctor&>(*b.law));
  return b;
}

std::string chainName(const TypeInfo& ig2, const ConformanceHarness::Chain& c) {
  return ig2.name + " -> " + c.ip2->name + " -> " + c.law->name;
}

void orderSymmetry(const ConformanceHarness& h, const TypeInfo& ig2, const ConformanceHarness::Chain& chain) {
  if (ig2.dispatchTypes[0] != ig2.dispatchTypes[1]) {
    GTEST_SKIP() << ig2.name << " takes its two shapes in a fixed order (" << ig2.dispatchTypes[0] << ", "
                 << ig2.dispatchTypes[1] << "); the kernel's dispatch mirrors the pair";
  }
  Built b = buildChain(h, ig2, chain);
  ASSERT_TRUE(b.probe) << b.why;
  ContactProbe& p = *b.probe;
  const Real d0 = p.touchDistance();
  ASSERT_GT(d0, 0) << chainName(ig2, chain) << ": the sample bodies never touch along the probe direction";
  const Real d = d0 - 0.01 * p.size();
  const auto a = p.probe(d, false), s = p.probe(d, true);
  ASSERT_TRUE(a.touching && s.touching) << chainName(ig2, chain) << ": no contact at overlap 1 % of the size";
  const Real f = a.force1.norm();
  ASSERT_GT(f, 0) << "no force at overlap";
  EXPECT_NEAR(a.depth, s.depth, 1e-6 * std::abs(a.depth)) << "depth depends on the body order";
  EXPECT_LT((a.normal + s.normal).norm(), 1e-6) << "normal not reversed with the body order";
  // Force on body 0: body 1 of the first contact, body 2 (minus force1) of the swapped one.
  EXPECT_LT((a.force1 + s.force1).norm(), 1e-6 * f)
      << "force on body 0: " << a.force1.transpose() << " vs " << (-s.force1).transpose();
  EXPECT_LT((a.torque1 - s.torque2).norm(), 1e-6 * f * p.size() + 1e-300)
      << "torque on body 0: " << a.torque1.transpose() << " vs " << s.torque2.transpose();
}

void zeroForceWithoutOverlap(const ConformanceHarness& h, const TypeInfo& ig2, const ConformanceHarness::Chain& chain) {
  Built b = buildChain(h, ig2, chain);
  ASSERT_TRUE(b.probe) << b.why;
  ContactProbe& p = *b.probe;
  const Real d0 = p.touchDistance();
  ASSERT_GT(d0, 0) << chainName(ig2, chain) << ": the sample bodies never touch along the probe direction";
  if (std::isfinite(p.reach())) {
    // Beyond the sum of the bounding radii the shapes cannot overlap: a contact there
    // pushes bodies apart before they touch (and the collider would not even see it).
    EXPECT_LE(d0, p.reach() * (1 + 1e-9)) << chainName(ig2, chain) << ": first touch at distance " << d0
                                          << ", beyond the bounding radii (" << p.reach() << ")";
  }
  const auto loaded = p.probe(d0 - 0.01 * p.size());
  ASSERT_TRUE(loaded.touching) << "no contact at overlap 1 % of the size";
  const Real fRef = loaded.force1.norm();
  ASSERT_GT(fRef, 0) << "no force at overlap 1 % of the size";
  std::vector<Real> gaps = {d0, d0 * (1 + 1e-9), d0 + 1e-3 * p.size(), d0 + 0.1 * p.size(), d0 + p.size()};
  if (std::isfinite(p.reach())) gaps.push_back(1.5 * p.reach());
  for (Real d : gaps) {
    const auto r = p.probe(d);
    if (!r.touching) continue;
    EXPECT_LE(r.depth, 1e-12 * p.size()) << "distance " << d << " (first touch " << d0 << "): overlap " << r.depth;
    EXPECT_LE(r.force1.norm(), 1e-9 * fRef) << chainName(ig2, chain) << ": force " << r.force1.transpose()
                                            << " at distance " << d << " without overlap (first touch " << d0 << ")";
  }
}

void noEnergyGain(const ConformanceHarness& h, const TypeInfo& ig2, const ConformanceHarness::Chain& chain) {
  Built b = buildChain(h, ig2, chain);
  ASSERT_TRUE(b.probe) << b.why;
  ContactProbe& p = *b.probe;
  const Real d0 = p.touchDistance();
  ASSERT_GT(d0, 0) << chainName(ig2, chain) << ": the sample bodies never touch along the probe direction";
  p.scene().bodies.pos[1] = d0 * p.direction();
  const Vector3r n = p.direction();
  const Vector3r t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  const Real delta = 0.01 * p.size(), s = 0.5 * delta;
  // Load, shear around a square, unload: every path back to where it started.
  const std::vector<Vector3r> loop = {Vector3r::Zero(),    -delta * n, -delta * n + s * t1, -delta * n + s * (t1 + t2),
                                      -delta * n + s * t2, -delta * n, Vector3r::Zero()};
  const auto c = p.cycle(loop, 200);
  ASSERT_GT(c.touchingSteps, 0) << "never in contact during the cycle";
  ASSERT_GT(c.maxForce, 0);
  const Real scale = c.maxForce * delta;
  EXPECT_LE(c.work, 1e-3 * scale) << chainName(ig2, chain) << ": the contact did work " << c.work
                                  << " J on the moving body over a closed cycle (largest force " << c.maxForce
                                  << " N, overlap " << delta << " m): energy is created";
  std::printf("  %s: work over the closed cycle %.6g J (%.3g of F_max * overlap)\n", chainName(ig2, chain).c_str(),
              c.work, c.work / scale);
}

std::string ident(const std::string& s) {
  std::string out;
  for (char ch : s) out += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_') ? ch : '_';
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  std::string plugin, samples;
  std::vector<fs::path> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* opt) -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "sudodem-conformance: %s needs a value\n", opt);
        std::exit(kExitInput);
      }
      return argv[++i];
    };
    if (a == "--plugin") {
      plugin = value("--plugin");
    } else if (a == "--plugin-path") {
      paths.emplace_back(value("--plugin-path"));
    } else if (a == "--samples") {
      samples = value("--samples");
    } else {
      std::fprintf(stderr,
                   "sudodem-conformance: unknown argument '%s'\nusage: sudodem-conformance --plugin FILE.so "
                   "[--plugin-path DIR]... [--samples FILE.json] [--gtest_filter=...]\n",
                   a.c_str());
      return kExitInput;
    }
  }
  if (plugin.empty()) {
    std::fprintf(stderr, "sudodem-conformance: --plugin FILE.so is required\n");
    return kExitInput;
  }
  static std::unique_ptr<ConformanceHarness> harness;
  try {
    harness = std::make_unique<ConformanceHarness>(plugin, paths, samples);
  } catch (const InputError& e) {
    for (const auto& p : e.problems()) std::fprintf(stderr, "%s\n", p.format().c_str());
    return kExitInput;
  }
  const ConformanceHarness& h = *harness;
  const auto types = h.types();
  if (types.empty()) {
    std::fprintf(stderr, "sudodem-conformance: %s registers no types\n", plugin.c_str());
    return 1;
  }
  for (const TypeInfo* t : types) {
    add("Schema", ident(t->name) + "_documented", [t] { documented(*t); });
    add("Schema", ident(t->name) + "_defaults_valid", [&h, t] { defaultsValid(h, *t); });
    add("Schema", ident(t->name) + "_round_trip", [&h, t] { roundTrip(h, *t); });
    if (t->kind != Kind::GeomFunctor || t->dispatchTypes.size() != 2) continue;
    const auto chains = h.chainsFor(*t);
    if (chains.empty()) {
      add("Ig2", ident(t->name) + "_has_a_law", [t] {
        FAIL() << "no loaded law takes the geometry " << t->produces << " of " << t->name
               << " (load the plugin that has one with --plugin-path)";
      });
      continue;
    }
    add("Ig2", ident(t->name) + "_order_symmetry", [&h, t, c = chains.front()] { orderSymmetry(h, *t, c); });
    add("Ig2", ident(t->name) + "_zero_force_without_overlap",
        [&h, t, c = chains.front()] { zeroForceWithoutOverlap(h, *t, c); });
    for (const auto& c : chains) {
      add("Ig2", ident(t->name) + "_no_energy_gain_" + ident(c.law->name), [&h, t, c] { noEnergyGain(h, *t, c); });
    }
  }
  std::printf("sudodem-conformance: plugin '%s' (%s), %zu types\n", h.pluginName().c_str(), plugin.c_str(),
              types.size());
  return RUN_ALL_TESTS();
}

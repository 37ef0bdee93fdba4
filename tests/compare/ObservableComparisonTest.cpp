// SPDX-License-Identifier: GPL-3.0-or-later
#include "ObservableComparison.hpp"

#include "sudodem/kernel/Diagnostics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace sudodem {
namespace {

using nlohmann::json;

json sample(long long step, double x, double fx, json ori = {1, 0, 0, 0}, int contacts = 1) {
  return {{"step", step},          {"pos", {{x, 0, 0}}},
          {"ori", {ori}},          {"vel", {{0, 0, 0}}},
          {"angVel", {{0, 0, 0}}}, {"force", {{fx, 0, 0}}},
          {"torque", {{0, 0, 0}}}, {"contacts", contacts},
          {"kineticEnergy", 0.0},  {"stress", json::array({0, 0, 0, 0, 0, 0, 0, 0, 0})}};
}

json doc(std::vector<json> samples) { return {{"samples", samples}}; }

const ObservableComparison::FieldReport& field(const ObservableComparison::Report& r, const std::string& name) {
  for (const auto& f : r.fields) {
    if (f.field == name) return f;
  }
  throw std::logic_error("no field " + name);
}

TEST(ObservableComparison, IdenticalRunsPassBitForBit) {
  const json a = doc({sample(1, 1.0, 10.0), sample(2, 1.5, 12.0)});
  const auto r = ObservableComparison(ObservableComparison::defaultTolerances()).compare(a, a);
  EXPECT_TRUE(r.pass());
  for (const auto& f : r.fields) EXPECT_TRUE(f.identical) << f.field;
}

TEST(ObservableComparison, ToleranceIsAtolPlusRtolTimesReference) {
  const json ref = doc({sample(1, 1.0, 100.0)});
  std::map<std::string, Tolerance> t = {{"default", {1e-3, 0}}, {"force", {1e-3, 0.5}}};
  // 100 * 1e-3 + 0.5 = 0.6: a difference of 0.59 passes, 0.61 does not.
  EXPECT_TRUE(ObservableComparison(t).compare(ref, doc({sample(1, 1.0, 100.59)})).pass());
  const auto r = ObservableComparison(t).compare(ref, doc({sample(1, 1.0, 100.61)}));
  EXPECT_FALSE(r.pass());
  const auto& f = field(r, "force");
  EXPECT_FALSE(f.pass);
  EXPECT_EQ(f.step, 1);
  EXPECT_EQ(f.body, 0);
  EXPECT_EQ(f.component, 0);
  EXPECT_NEAR(f.maxAbs, 0.61, 1e-12);
  EXPECT_NEAR(f.tolerance, 0.6, 1e-12);
  EXPECT_TRUE(field(r, "pos").pass);
}

TEST(ObservableComparison, OppositeQuaternionsAreTheSameRotation) {
  const double c = std::sqrt(0.5);
  const json a = doc({sample(1, 1.0, 1.0, {c, c, 0, 0})});
  const json b = doc({sample(1, 1.0, 1.0, {-c, -c, 0, 0})});
  const auto r = ObservableComparison(ObservableComparison::defaultTolerances()).compare(a, b);
  EXPECT_TRUE(field(r, "ori").pass);
  EXPECT_TRUE(field(r, "ori").identical);
}

TEST(ObservableComparison, MissingSamplesAndBodiesAreStructuralDifferences) {
  const json a = doc({sample(1, 1.0, 1.0), sample(2, 1.0, 1.0)});
  const json b = doc({sample(1, 1.0, 1.0)});
  const auto r = ObservableComparison(ObservableComparison::defaultTolerances()).compare(a, b);
  EXPECT_FALSE(r.pass());
  ASSERT_FALSE(r.structural.empty());
  EXPECT_NE(r.structural[0].find("steps 2"), std::string::npos) << r.structural[0];
  json c = a;
  c["samples"][0]["pos"].push_back({0, 0, 0});
  EXPECT_FALSE(ObservableComparison(ObservableComparison::defaultTolerances()).compare(a, c).pass());
}

TEST(ObservableComparison, DefaultAtolScalesWithTheFieldAndCountsAreExact) {
  const json a = doc({sample(1, 2.0, -400.0), sample(2, 3.0, 100.0)});
  const auto t = ObservableComparison::defaultTolerances(1e-9, 1e-6);
  const auto r = ObservableComparison(t).compare(a, a);
  EXPECT_DOUBLE_EQ(r.tolerances.at("force").atol, 400.0 * 1e-6);
  EXPECT_DOUBLE_EQ(r.tolerances.at("pos").atol, 3.0 * 1e-6);
  EXPECT_EQ(r.tolerances.at("contacts").atol, 0.0);
  EXPECT_EQ(r.tolerances.at("contacts").rtol, 0.0);
  EXPECT_FALSE(
      ObservableComparison(t).compare(a, doc({sample(1, 2.0, -400.0, {1, 0, 0, 0}, 2), sample(2, 3.0, 100.0)})).pass());
}

TEST(ObservableComparison, ScaledAtolIsDecidedWithTheWholeRun) {
  // At step 1 the force is 1 and differs by 1e-3; with atol = 1e-3 x the largest force of
  // the run (1000 at step 2) that is within tolerance, though beyond 1e-3 x step 1's scale.
  const std::map<std::string, Tolerance> t = {{"default", {0, 0, 1e-3}}};
  const json a = doc({sample(1, 0, 1.0), sample(2, 0, 1000.0)});
  const auto r = ObservableComparison(t).compare(a, doc({sample(1, 0, 1.001), sample(2, 0, 1000.0)}));
  EXPECT_TRUE(field(r, "force").pass);
  EXPECT_EQ(field(r, "force").firstBeyond, -1);
  // Twice that difference at step 1 is beyond, and step 1 is where it first is.
  const auto r2 = ObservableComparison(t).compare(a, doc({sample(1, 0, 3.0), sample(2, 0, 1000.0)}));
  EXPECT_FALSE(field(r2, "force").pass);
  EXPECT_EQ(field(r2, "force").firstBeyond, 1);
  EXPECT_EQ(field(r2, "force").step, 1);
}

TEST(ObservableComparison, FirstStepBeyondToleranceOfAGrowingDifference) {
  const std::map<std::string, Tolerance> t = {{"default", {0, 0.05, 0}}};
  std::vector<json> ref, run;
  for (int i = 1; i <= 10; ++i) {
    ref.push_back(sample(10 * i, 0, 5.0));
    run.push_back(sample(10 * i, 0, 5.0 + 0.01 * i));  // beyond 0.05 from step 60 on
  }
  const auto r = ObservableComparison(t).compare(doc(ref), doc(run));
  const auto& f = field(r, "force");
  EXPECT_FALSE(f.pass);
  EXPECT_EQ(f.firstBeyond, 60);
  EXPECT_EQ(f.step, 100);  // the worst place is the last, largest difference
  EXPECT_NEAR(f.maxAbs, 0.1, 1e-12);
}

/// The worst place the streaming comparison reports is the one a search over every value
/// finds, for an atol known only at the end.
TEST(ObservableComparison, WorstPlaceMatchesAFullSearch) {
  std::uint64_t state = 12345;
  auto uniform = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (double rtol : {0.0, 1e-3, 0.5}) {
    for (double atolScale : {0.0, 1e-4, 1e-1}) {
      const std::map<std::string, Tolerance> t = {{"default", {rtol, 0, atolScale}}};
      ObservableComparison cmp(t);
      struct Value {
        long long step, body;
        int k;
        double ref, err;
      };
      std::vector<Value> all;
      double scale = 0;
      for (long long step = 1; step <= 40; ++step) {
        ObservableSample a, b;
        a.step = b.step = step;
        for (long long body = 0; body < 25; ++body) {
          for (int k = 0; k < 3; ++k) {
            const double ref = (uniform() - 0.5) * std::pow(10.0, 4 * uniform());
            const double err = uniform() < 0.3 ? 0.0 : uniform() * std::pow(10.0, 3 * uniform() - 3);
            a.force.push_back(ref);
            b.force.push_back(ref + err);
            all.push_back({step, body, k, ref, std::abs((ref + err) - ref)});
            scale = std::max(scale, std::abs(ref));
          }
        }
        for (auto* v : {&a.pos, &a.vel, &a.angVel, &a.torque, &b.pos, &b.vel, &b.angVel, &b.torque}) v->assign(75, 0);
        a.ori.assign(100, 0.5);
        b.ori.assign(100, 0.5);
        cmp.add(a, b);
      }
      const double atol = atolScale * scale;
      const Value* worst = nullptr;
      double worstRatio = -1;
      for (const auto& v : all) {
        const double tol = atol + rtol * std::abs(v.ref);
        const double ratio = tol > 0 ? v.err / tol : (v.err > 0 ? std::numeric_limits<double>::infinity() : 0);
        if (ratio > worstRatio) {
          worstRatio = ratio;
          worst = &v;
        }
      }
      const auto f = field(cmp.report(), "force");
      ASSERT_NE(worst, nullptr);
      EXPECT_EQ(f.step, worst->step) << rtol << " " << atolScale;
      EXPECT_EQ(f.body, worst->body) << rtol << " " << atolScale;
      EXPECT_EQ(f.component, worst->k) << rtol << " " << atolScale;
      EXPECT_DOUBLE_EQ(f.worstRatio, worstRatio);
    }
  }
}

TEST(ObservableComparison, SampleSurvivesJsonAndBinaryRoundTrips) {
  const json j = sample(7, 0.25, -3.5, {0.5, 0.5, 0.5, 0.5}, 3);
  const ObservableSample s = ObservableSample::fromJson(j, "x.json", "/samples/0");
  EXPECT_EQ(s.step, 7);
  EXPECT_EQ(s.bodies(), 1u);
  EXPECT_EQ(s.toJson()["pos"], j["pos"]);
  EXPECT_EQ(s.toJson()["contacts"], 3);
  std::string bytes;
  s.encode(bytes);
  ObservableSample back;
  ASSERT_TRUE(back.decode(bytes.data(), bytes.size()));
  EXPECT_EQ(back.toJson(), s.toJson());
  EXPECT_FALSE(back.decode(bytes.data(), bytes.size() - 1));
  // A scene without bodies has empty per-body arrays.
  ObservableSample empty;
  empty.step = 3;
  bytes.clear();
  empty.encode(bytes);
  ASSERT_TRUE(back.decode(bytes.data(), bytes.size()));
  EXPECT_EQ(back.step, 3);
  EXPECT_EQ(back.bodies(), 0u);
}

TEST(ObservableComparison, MalformedSampleNamesItsPointer) {
  json j = sample(1, 0, 0);
  j["force"][0] = {1, 2};
  try {
    ObservableSample::fromJson(j, "ref.json", "/observables/samples/4");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().at(0).file, "ref.json");
    EXPECT_EQ(e.problems().at(0).pointer, "/observables/samples/4/force/0");
  }
}

TEST(ObservableComparison, NanAndInfinityAreNeverWithinTolerance) {
  const json a = doc({sample(1, 1.0, 1.0)});
  const std::map<std::string, Tolerance> loose = {{"default", {1, 1e300}}};
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    json b = a;
    b["samples"][0]["force"][0][0] = bad;
    EXPECT_FALSE(ObservableComparison(loose).compare(a, b).pass()) << bad;
  }
}

}  // namespace
}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "ObservableComparison.hpp"

#include <gtest/gtest.h>

#include <cmath>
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
  const auto r = ObservableComparison(ObservableComparison::defaultTolerances(a)).compare(a, a);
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
  const auto r = ObservableComparison(ObservableComparison::defaultTolerances(a)).compare(a, b);
  EXPECT_TRUE(field(r, "ori").pass);
  EXPECT_TRUE(field(r, "ori").identical);
}

TEST(ObservableComparison, MissingSamplesAndBodiesAreStructuralDifferences) {
  const json a = doc({sample(1, 1.0, 1.0), sample(2, 1.0, 1.0)});
  const json b = doc({sample(1, 1.0, 1.0)});
  const auto r = ObservableComparison(ObservableComparison::defaultTolerances(a)).compare(a, b);
  EXPECT_FALSE(r.pass());
  ASSERT_FALSE(r.structural.empty());
  EXPECT_NE(r.structural[0].find("steps 2"), std::string::npos) << r.structural[0];
  json c = a;
  c["samples"][0]["pos"].push_back({0, 0, 0});
  EXPECT_FALSE(ObservableComparison(ObservableComparison::defaultTolerances(a)).compare(a, c).pass());
}

TEST(ObservableComparison, DefaultAtolScalesWithTheFieldAndCountsAreExact) {
  const json a = doc({sample(1, 2.0, -400.0), sample(2, 3.0, 100.0)});
  const auto t = ObservableComparison::defaultTolerances(a, 1e-9, 1e-6);
  EXPECT_DOUBLE_EQ(t.at("force").atol, 400.0 * 1e-6);
  EXPECT_DOUBLE_EQ(t.at("pos").atol, 3.0 * 1e-6);
  EXPECT_EQ(t.at("contacts").atol, 0.0);
  EXPECT_EQ(t.at("contacts").rtol, 0.0);
  EXPECT_FALSE(
      ObservableComparison(t).compare(a, doc({sample(1, 2.0, -400.0, {1, 0, 0, 0}, 2), sample(2, 3.0, 100.0)})).pass());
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

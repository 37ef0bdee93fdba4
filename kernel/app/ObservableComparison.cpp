// SPDX-License-Identifier: GPL-3.0-or-later
#include "ObservableComparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace sudodem {

using nlohmann::json;

namespace {

bool perBody(const std::string& f) {
  return f == "pos" || f == "ori" || f == "vel" || f == "angVel" || f == "force" || f == "torque";
}

/// Values of one field of one sample, flattened: (body, component, value).
struct Flat {
  long long body;
  int component;
  double value;
};

std::vector<Flat> flatten(const json& sample, const std::string& field) {
  std::vector<Flat> out;
  if (!sample.contains(field)) return out;
  const json& v = sample[field];
  if (perBody(field)) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      for (std::size_t k = 0; k < v[i].size(); ++k) {
        out.push_back({static_cast<long long>(i), static_cast<int>(k), v[i][k].get<double>()});
      }
    }
  } else if (v.is_array()) {
    for (std::size_t k = 0; k < v.size(); ++k) out.push_back({-1, static_cast<int>(k), v[k].get<double>()});
  } else if (v.is_number()) {
    out.push_back({-1, -1, v.get<double>()});
  }
  return out;
}

/// q and -q are one rotation: compare the test quaternion with the sign that matches.
void alignQuaternions(const json& ref, json& test) {
  if (!ref.contains("ori") || !test.contains("ori")) return;
  const json& a = ref["ori"];
  json& b = test["ori"];
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    double dot = 0;
    for (std::size_t k = 0; k < 4 && k < a[i].size() && k < b[i].size(); ++k) {
      dot += a[i][k].get<double>() * b[i][k].get<double>();
    }
    if (dot < 0) {
      for (auto& x : b[i]) x = -x.get<double>();
    }
  }
}

std::map<long long, const json*> byStep(const json& doc) {
  std::map<long long, const json*> m;
  if (doc.contains("samples")) {
    for (const auto& s : doc["samples"]) m[s.value("step", -1LL)] = &s;
  }
  return m;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

}  // namespace

const std::vector<std::string>& ObservableComparison::fieldNames() {
  static const std::vector<std::string> names = {"pos",    "ori",      "vel",           "angVel", "force",
                                                 "torque", "contacts", "kineticEnergy", "stress"};
  return names;
}

bool ObservableComparison::Report::pass() const { return structural.empty() && failedFields() == 0; }

std::size_t ObservableComparison::Report::failedFields() const {
  return static_cast<std::size_t>(std::count_if(fields.begin(), fields.end(), [](const auto& f) { return !f.pass; }));
}

Tolerance ObservableComparison::toleranceFor(const std::string& field) const {
  auto it = tol_.find(field);
  if (it != tol_.end()) return it->second;
  it = tol_.find("default");
  return it != tol_.end() ? it->second : Tolerance{};
}

ObservableComparison::Report ObservableComparison::compare(const json& reference, const json& test) const {
  Report r;
  const auto refSteps = byStep(reference), testSteps = byStep(test);
  std::vector<long long> missing, extra;
  for (const auto& [step, s] : refSteps) {
    if (!testSteps.count(step)) missing.push_back(step);
  }
  for (const auto& [step, s] : testSteps) {
    if (!refSteps.count(step)) extra.push_back(step);
  }
  auto list = [](const std::vector<long long>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size() && i < 8; ++i) s += (i ? ", " : "") + std::to_string(v[i]);
    if (v.size() > 8) s += ", ... (" + std::to_string(v.size()) + " in all)";
    return s;
  };
  if (!missing.empty()) r.structural.push_back("samples of the reference missing from the run: steps " + list(missing));
  if (!extra.empty()) r.structural.push_back("samples of the run not in the reference: steps " + list(extra));

  for (const auto& field : fieldNames()) {
    FieldReport fr;
    fr.field = field;
    const Tolerance t = toleranceFor(field);
    fr.tolerance = t.atol;
    double sum = 0;
    bool havePlace = false;
    for (const auto& [step, refSample] : refSteps) {
      auto it = testSteps.find(step);
      if (it == testSteps.end()) continue;
      json testSample = *it->second;
      if (field == "ori") alignQuaternions(*refSample, testSample);
      const auto a = flatten(*refSample, field), b = flatten(testSample, field);
      if (a.size() != b.size()) {
        r.structural.push_back(field + " at step " + std::to_string(step) + ": " + std::to_string(a.size()) +
                               " values in the reference, " + std::to_string(b.size()) + " in the run" +
                               (perBody(field) ? " (a different number of bodies)" : ""));
        fr.pass = false;
        continue;
      }
      for (std::size_t i = 0; i < a.size(); ++i) {
        const double ref = a[i].value, val = b[i].value;
        const double err = std::abs(val - ref);
        const double tol = t.atol + t.rtol * std::abs(ref);
        if (!(val == ref) && !(std::isnan(val) && std::isnan(ref))) fr.identical = false;
        const bool bad = std::isnan(err) || err > tol;
        if (bad) fr.pass = false;
        const double ratio = std::isnan(err)
                                 ? std::numeric_limits<double>::infinity()
                                 : (tol > 0 ? err / tol : (err > 0 ? std::numeric_limits<double>::infinity() : 0.0));
        ++fr.values;
        sum += std::isnan(err) ? 0 : err;
        fr.maxAbs = std::max(fr.maxAbs, std::isnan(err) ? std::numeric_limits<double>::infinity() : err);
        if (ref != 0) fr.maxRel = std::max(fr.maxRel, err / std::abs(ref));
        if (!havePlace || ratio > fr.worstRatio) {
          havePlace = true;
          fr.worstRatio = ratio;
          fr.step = step;
          fr.body = a[i].body;
          fr.component = a[i].component;
          fr.refValue = ref;
          fr.testValue = val;
          fr.tolerance = tol;
        }
      }
    }
    fr.meanAbs = fr.values ? sum / static_cast<double>(fr.values) : 0;
    r.fields.push_back(fr);
  }
  return r;
}

std::map<std::string, Tolerance> ObservableComparison::defaultTolerances(const json& reference, double rtol,
                                                                         double atolScale) {
  std::map<std::string, Tolerance> t;
  t["default"] = {rtol, 0};
  for (const auto& field : fieldNames()) {
    double scale = 0;
    if (reference.contains("samples")) {
      for (const auto& s : reference["samples"]) {
        for (const auto& f : flatten(s, field)) scale = std::max(scale, std::abs(f.value));
      }
    }
    // A count is exact.
    t[field] = {field == "contacts" ? 0.0 : rtol, field == "contacts" ? 0.0 : atolScale * scale};
  }
  return t;
}

json ObservableComparison::toJson(const std::map<std::string, Tolerance>& t) {
  json out = json::object();
  for (const auto& [k, v] : t) out[k] = {{"rtol", v.rtol}, {"atol", v.atol}};
  return out;
}

std::string ObservableComparison::format(const Report& r) {
  static const char* comp3 = "xyz";
  static const char* comp4 = "wxyz";
  std::string out;
  char line[512];
  std::snprintf(line, sizeof(line), "%-14s %8s %12s %12s %12s  %-26s %12s %12s %12s  %s\n", "field", "values",
                "max |a-b|", "mean |a-b|", "max rel", "worst at", "reference", "run", "tolerance", "status");
  out += line;
  for (const auto& f : r.fields) {
    std::string where = "-";
    // A field without any difference has no "worst" place worth naming.
    if (f.step >= 0 && f.maxAbs > 0) {
      where = "step " + std::to_string(f.step);
      if (f.body >= 0) where += ", body " + std::to_string(f.body);
      if (f.component >= 0) {
        if (f.field == "ori") {
          where += std::string(", ") + comp4[f.component];
        } else if (f.field == "stress") {
          where += std::string(", ") + comp3[f.component / 3] + comp3[f.component % 3];
        } else {
          where += std::string(", ") + comp3[f.component];
        }
      }
    }
    const char* status = !f.pass ? "DIFFERENT" : (f.identical ? "identical" : "ok");
    std::snprintf(line, sizeof(line), "%-14s %8zu %12s %12s %12s  %-26s %12s %12s %12s  %s\n", f.field.c_str(),
                  f.values, num(f.maxAbs).c_str(), num(f.meanAbs).c_str(), num(f.maxRel).c_str(), where.c_str(),
                  num(f.refValue).c_str(), num(f.testValue).c_str(), num(f.tolerance).c_str(), status);
    out += line;
  }
  for (const auto& s : r.structural) out += "structural difference: " + s + "\n";
  return out;
}

}  // namespace sudodem

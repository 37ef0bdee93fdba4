// SPDX-License-Identifier: GPL-3.0-or-later
#include "ObservableComparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sudodem {

using nlohmann::json;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Bounds the candidate places of a field; the front of (err, err/|ref|) is a few dozen
/// places for real runs, this only guards against pathological ones.
constexpr std::size_t kMaxFront = 1024;
/// Structural differences listed one by one before they are only counted.
constexpr std::size_t kMaxStructural = 20;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

double ratioAt(double err, double tol) {
  if (!std::isfinite(err)) return kInf;
  if (tol > 0) return err / tol;
  return err > 0 ? kInf : 0.0;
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

ObservableComparison::ObservableComparison(std::map<std::string, Tolerance> tolerances) : tol_(std::move(tolerances)) {
  for (const auto& name : fieldNames()) {
    Field f;
    f.name = name;
    f.tol = toleranceFor(name);
    fields_.push_back(std::move(f));
  }
}

Tolerance ObservableComparison::toleranceFor(const std::string& field) const {
  auto it = tol_.find(field);
  if (it != tol_.end()) return it->second;
  it = tol_.find("default");
  return it != tol_.end() ? it->second : Tolerance{};
}

void ObservableComparison::consider(Field& f, const Place& p, double rtol) {
  if (!std::isfinite(p.err)) {
    if (!f.haveInfinite) {
      f.haveInfinite = true;
      f.infinite = p;
    }
    return;
  }
  if (p.err > 0 && rtol * p.mag == 0 && !f.haveUntolerated) {
    f.haveUntolerated = true;
    f.untolerated = p;
  }
  auto& fr = f.front;
  // The front is sorted by err with err/|ref| decreasing: the first place with an err at
  // least p's has the largest err/|ref| of all such places.
  auto it = std::lower_bound(fr.begin(), fr.end(), p.err, [](const Place& q, double e) { return q.err < e; });
  if (it != fr.end() && it->err * p.mag >= p.err * it->mag) return;
  auto first = it;
  while (first != fr.begin() && std::prev(first)->err * p.mag <= p.err * std::prev(first)->mag) --first;
  it = fr.erase(first, it);
  fr.insert(it, p);
  if (fr.size() > kMaxFront) fr.erase(fr.begin());
}

void ObservableComparison::addScale(const ObservableSample& reference) {
  for (auto& f : fields_) {
    const auto v = reference.field(f.name);
    for (std::size_t i = 0; i < v.size; ++i) f.scale = std::max(f.scale, std::abs(v.data[i]));
  }
}

void ObservableComparison::add(const ObservableSample& reference, const ObservableSample& test) {
  addScale(reference);
  ++samples_;
  for (auto& f : fields_) {
    const auto a = reference.field(f.name), b = test.field(f.name);
    if (a.size != b.size) {
      ++structuralCount_;
      if (structural_.size() < kMaxStructural) {
        structural_.push_back(f.name + " at step " + std::to_string(reference.step) + ": " + std::to_string(a.size) +
                              " values in the reference, " + std::to_string(b.size) + " in the run" +
                              (a.perBody ? " (a different number of bodies)" : ""));
      }
      f.structural = true;
      continue;
    }
    const double rtol = f.tol.rtol;
    double stepExcess = -kInf;
    const std::size_t width = a.perBody ? static_cast<std::size_t>(a.perBody) : a.size;
    for (std::size_t i0 = 0; i0 < a.size; i0 += width) {
      // q and -q are one rotation: compare the test quaternion with the sign that matches.
      double sign = 1;
      if (f.name == "ori") {
        double dot = 0;
        for (std::size_t k = 0; k < width; ++k) dot += a.data[i0 + k] * b.data[i0 + k];
        if (dot < 0) sign = -1;
      }
      for (std::size_t k = 0; k < width; ++k) {
        const double ref = a.data[i0 + k], val = sign * b.data[i0 + k];
        double err = std::abs(val - ref);
        if (!(val == ref) && !(std::isnan(val) && std::isnan(ref))) f.identical = false;
        ++f.values;
        if (std::isnan(err)) {
          err = kInf;
        } else {
          f.sum += err;
        }
        f.maxAbs = std::max(f.maxAbs, err);
        if (ref != 0) f.maxRel = std::max(f.maxRel, err / std::abs(ref));
        const double mag = std::abs(ref);
        const double excess = std::isfinite(err) ? err - rtol * mag : kInf;
        stepExcess = std::max(stepExcess, excess);
        // Most values of a comparison are identical: such a place can only matter as the
        // first one.
        if (err == 0 && (!f.front.empty() || f.haveInfinite)) continue;
        consider(f,
                 {reference.step, a.perBody ? static_cast<long long>(i0 / width) : -1,
                  a.perBody || a.size > 1 ? static_cast<int>(k) : -1, ref, val,
                  std::isnan(val - ref) ? std::numeric_limits<double>::quiet_NaN() : err, mag, seq_++},
                 rtol);
      }
    }
    if (a.size > 0) f.anyValue = true;
    if (stepExcess > f.maxExcess) {
      f.maxExcess = stepExcess;
      f.records.emplace_back(reference.step, stepExcess);
    }
  }
}

void ObservableComparison::onlyInReference(long long step) {
  if (missing_.size() < 8) missing_.push_back(step);
  ++missingCount_;
}

void ObservableComparison::onlyInTest(long long step) {
  if (extra_.size() < 8) extra_.push_back(step);
  ++extraCount_;
}

ObservableComparison::Report ObservableComparison::report() const {
  Report r;
  r.samples = samples_;
  auto list = [](const std::vector<long long>& v, std::size_t count) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
    if (count > v.size()) s += ", ... (" + std::to_string(count) + " in all)";
    return s;
  };
  if (missingCount_ > 0)
    r.structural.push_back("samples of the reference missing from the run: steps " + list(missing_, missingCount_));
  if (extraCount_ > 0)
    r.structural.push_back("samples of the run not in the reference: steps " + list(extra_, extraCount_));
  r.structural.insert(r.structural.end(), structural_.begin(), structural_.end());
  if (structuralCount_ > structural_.size()) {
    r.structural.push_back("... and " + std::to_string(structuralCount_ - structural_.size()) +
                           " more differences in the number of values");
  }

  for (const auto& f : fields_) {
    const double atol = f.tol.atol + f.tol.atolScale * f.scale;
    r.tolerances[f.name] = {f.tol.rtol, atol, 0};
    FieldReport fr;
    fr.field = f.name;
    fr.values = f.values;
    fr.maxAbs = f.maxAbs;
    fr.maxRel = f.maxRel;
    fr.meanAbs = f.values ? f.sum / static_cast<double>(f.values) : 0;
    fr.identical = f.identical;
    fr.tolerance = atol;
    fr.pass = !f.structural && !(f.maxExcess > atol);
    for (const auto& [step, excess] : f.records) {
      if (excess > atol) {
        fr.firstBeyond = step;
        break;
      }
    }
    const Place* worst = nullptr;
    double worstRatio = 0;
    // Infinitely far beyond: the first such place, as a search in order would name it.
    if (f.haveInfinite) worst = &f.infinite;
    if (atol == 0 && f.haveUntolerated && (worst == nullptr || f.untolerated.seq < worst->seq)) worst = &f.untolerated;
    if (worst != nullptr) {
      worstRatio = kInf;
    } else {
      for (const auto& p : f.front) {
        const double ratio = ratioAt(p.err, atol + f.tol.rtol * p.mag);
        if (worst == nullptr || ratio > worstRatio || (ratio == worstRatio && p.seq < worst->seq)) {
          worst = &p;
          worstRatio = ratio;
        }
      }
    }
    if (worst != nullptr) {
      fr.worstRatio = worstRatio;
      fr.step = worst->step;
      fr.body = worst->body;
      fr.component = worst->component;
      fr.refValue = worst->ref;
      fr.testValue = worst->test;
      fr.tolerance = atol + f.tol.rtol * worst->mag;
    }
    r.fields.push_back(fr);
  }
  return r;
}

ObservableComparison::Report ObservableComparison::compare(const json& reference, const json& test) {
  auto byStep = [](const json& doc) {
    std::map<long long, ObservableSample> m;
    if (doc.contains("samples")) {
      const json& s = doc["samples"];
      for (std::size_t i = 0; i < s.size(); ++i) {
        auto sample = ObservableSample::fromJson(s[i], "", "/samples/" + std::to_string(i));
        m.emplace(sample.step, std::move(sample));
      }
    }
    return m;
  };
  const auto a = byStep(reference), b = byStep(test);
  for (const auto& [step, s] : a) {
    auto it = b.find(step);
    if (it == b.end()) {
      onlyInReference(step);
    } else {
      add(s, it->second);
    }
  }
  for (const auto& [step, s] : b) {
    if (!a.count(step)) onlyInTest(step);
  }
  return report();
}

std::map<std::string, Tolerance> ObservableComparison::defaultTolerances(double rtol, double atolScale) {
  std::map<std::string, Tolerance> t;
  t["default"] = {rtol, 0, 0};
  for (const auto& field : fieldNames()) {
    // A count is exact.
    t[field] = field == "contacts" ? Tolerance{0, 0, 0} : Tolerance{rtol, 0, atolScale};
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
  char line[600];
  std::snprintf(line, sizeof(line), "%-14s %8s %12s %12s %12s  %-26s %12s %12s %12s  %-12s %s\n", "field", "values",
                "max |a-b|", "mean |a-b|", "max rel", "worst at", "reference", "run", "tolerance", "first beyond",
                "status");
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
    const std::string first = f.firstBeyond >= 0 ? "step " + std::to_string(f.firstBeyond) : "-";
    const char* status = !f.pass ? "DIFFERENT" : (f.identical ? "identical" : "ok");
    std::snprintf(line, sizeof(line), "%-14s %8zu %12s %12s %12s  %-26s %12s %12s %12s  %-12s %s\n", f.field.c_str(),
                  f.values, num(f.maxAbs).c_str(), num(f.meanAbs).c_str(), num(f.maxRel).c_str(), where.c_str(),
                  num(f.refValue).c_str(), num(f.testValue).c_str(), num(f.tolerance).c_str(), first.c_str(), status);
    out += line;
  }
  for (const auto& s : r.structural) out += "structural difference: " + s + "\n";
  return out;
}

}  // namespace sudodem

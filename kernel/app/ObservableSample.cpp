// SPDX-License-Identifier: GPL-3.0-or-later
#include "ObservableSample.hpp"

#include <cstdint>
#include <cstring>

#include "sudodem/kernel/Diagnostics.hpp"

namespace sudodem {

using nlohmann::json;

namespace {

struct PerBody {
  const char* name;
  std::vector<double> ObservableSample::*values;
  int width;
};

constexpr PerBody kPerBody[] = {{"pos", &ObservableSample::pos, 3},     {"ori", &ObservableSample::ori, 4},
                                {"vel", &ObservableSample::vel, 3},     {"angVel", &ObservableSample::angVel, 3},
                                {"force", &ObservableSample::force, 3}, {"torque", &ObservableSample::torque, 3}};

json rows(const std::vector<double>& v, int width) {
  json out = json::array();
  for (std::size_t i = 0; i + static_cast<std::size_t>(width) <= v.size(); i += static_cast<std::size_t>(width)) {
    json row = json::array();
    for (int k = 0; k < width; ++k) row.push_back(v[i + static_cast<std::size_t>(k)]);
    out.push_back(std::move(row));
  }
  return out;
}

double number(const json& j, const std::string& file, const std::string& ptr) {
  if (!j.is_number()) throw InputError(file, ptr, "expected a number, not " + j.dump());
  return j.get<double>();
}

const json& member(const json& j, const char* key, const std::string& file, const std::string& ptr) {
  if (!j.contains(key)) throw InputError(file, ptr + "/" + key, "missing (a sample holds every observable)");
  return j[key];
}

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <class T>
bool take(const char*& p, const char* end, T& v) {
  if (static_cast<std::size_t>(end - p) < sizeof(T)) return false;
  std::memcpy(&v, p, sizeof(T));
  p += sizeof(T);
  return true;
}

}  // namespace

ObservableSample::View ObservableSample::field(const std::string& name) const {
  for (const auto& f : kPerBody) {
    if (name == f.name) {
      const auto& v = this->*f.values;
      return {v.data(), v.size(), f.width};
    }
  }
  if (name == "contacts") return {&contacts, 1, 0};
  if (name == "kineticEnergy") return {&kineticEnergy, 1, 0};
  if (name == "stress") return {stress.data(), stress.size(), 0};
  return {nullptr, 0, 0};
}

json ObservableSample::toJson() const {
  json j = {{"step", step}, {"time", time}, {"bodies", bodies()}};
  for (const auto& f : kPerBody) j[f.name] = rows(this->*f.values, f.width);
  j["contacts"] = static_cast<long long>(contacts);
  j["kineticEnergy"] = kineticEnergy;
  j["stress"] = json(std::vector<double>(stress.begin(), stress.end()));
  return j;
}

ObservableSample ObservableSample::fromJson(const json& j, const std::string& file, const std::string& ptr) {
  if (!j.is_object()) throw InputError(file, ptr, "expected a sample object {\"step\": ..., \"pos\": ...}");
  ObservableSample s;
  const json& step = member(j, "step", file, ptr);
  if (!step.is_number_integer()) throw InputError(file, ptr + "/step", "expected an integer, not " + step.dump());
  s.step = step.get<long long>();
  if (j.contains("time")) s.time = number(j["time"], file, ptr + "/time");
  for (const auto& f : kPerBody) {
    const std::string fp = ptr + "/" + f.name;
    const json& a = member(j, f.name, file, ptr);
    if (!a.is_array()) throw InputError(file, fp, "expected an array with one row per body");
    auto& out = s.*f.values;
    out.reserve(a.size() * static_cast<std::size_t>(f.width));
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string rp = fp + "/" + std::to_string(i);
      if (!a[i].is_array() || a[i].size() != static_cast<std::size_t>(f.width)) {
        throw InputError(file, rp, "expected an array of " + std::to_string(f.width) + " numbers");
      }
      for (std::size_t k = 0; k < a[i].size(); ++k) out.push_back(number(a[i][k], file, rp + "/" + std::to_string(k)));
    }
  }
  s.contacts = number(member(j, "contacts", file, ptr), file, ptr + "/contacts");
  s.kineticEnergy = number(member(j, "kineticEnergy", file, ptr), file, ptr + "/kineticEnergy");
  const json& st = member(j, "stress", file, ptr);
  if (!st.is_array() || st.size() != 9) throw InputError(file, ptr + "/stress", "expected an array of 9 numbers");
  for (std::size_t k = 0; k < 9; ++k) s.stress[k] = number(st[k], file, ptr + "/stress/" + std::to_string(k));
  return s;
}

void ObservableSample::encode(std::string& out) const {
  put(out, static_cast<std::int64_t>(step));
  put(out, time);
  put(out, contacts);
  put(out, kineticEnergy);
  for (double v : stress) put(out, v);
  for (const auto& f : kPerBody) put(out, static_cast<std::uint64_t>((this->*f.values).size()));
  for (const auto& f : kPerBody) {
    const auto& v = this->*f.values;
    if (!v.empty()) out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  }
}

bool ObservableSample::decode(const char* p, std::size_t size) {
  const char* end = p + size;
  std::int64_t st = 0;
  if (!take(p, end, st) || !take(p, end, time) || !take(p, end, contacts) || !take(p, end, kineticEnergy)) return false;
  step = st;
  for (double& v : stress) {
    if (!take(p, end, v)) return false;
  }
  std::uint64_t sizes[std::size(kPerBody)];
  for (auto& n : sizes) {
    if (!take(p, end, n)) return false;
  }
  for (std::size_t i = 0; i < std::size(kPerBody); ++i) {
    if (sizes[i] > static_cast<std::uint64_t>(end - p) / sizeof(double)) return false;
    auto& v = this->*kPerBody[i].values;
    v.resize(sizes[i]);
    // memcpy must not see the null data() of an empty vector.
    if (sizes[i] > 0) std::memcpy(v.data(), p, sizes[i] * sizeof(double));
    p += sizes[i] * sizeof(double);
  }
  return p == end;
}

}  // namespace sudodem

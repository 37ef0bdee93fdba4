// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/SceneEstimate.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "sudodem/Generator.hpp"
#include "sudodem/Shape.hpp"
#include "sudodem/kernel/ComponentFactory.hpp"
#include "sudodem/kernel/Diagnostics.hpp"
#include "sudodem/kernel/Expression.hpp"
#include "sudodem/kernel/VariableResolver.hpp"

namespace sudodem {

using nlohmann::json;

namespace {

std::optional<std::uint64_t> readKiB(const char* file, const char* field) {
  std::ifstream in(file);
  std::string line;
  const std::string prefix = std::string(field) + ":";
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::istringstream s(line.substr(prefix.size()));
    std::uint64_t kib = 0;
    if (s >> kib) return kib * 1024;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> readNumber(const char* file) {
  std::ifstream in(file);
  std::string word;
  if (!(in >> word) || word == "max") return std::nullopt;
  std::uint64_t v = 0;
  std::istringstream s(word);
  if (s >> v) return v;
  return std::nullopt;
}

std::string count(std::uint64_t n) { return std::to_string(n); }

}  // namespace

std::optional<std::uint64_t> SceneEstimate::availableMemory() {
  std::optional<std::uint64_t> avail = readKiB("/proc/meminfo", "MemAvailable");
  // In a container the cgroup's limit may be far below what the host has free.
  const auto max = readNumber("/sys/fs/cgroup/memory.max");
  const auto used = readNumber("/sys/fs/cgroup/memory.current");
  if (max) {
    const std::uint64_t left = used && *used < *max ? *max - *used : (used ? 0 : *max);
    avail = avail ? std::min(*avail, left) : left;
  }
  return avail;
}

std::optional<std::uint64_t> SceneEstimate::parseSize(const std::string& text) {
  std::string t;
  for (char c : text) {
    if (!std::isspace(static_cast<unsigned char>(c)))
      t += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  if (t == "UNLIMITED" || t == "NONE") return 0;
  std::size_t end = 0;
  while (end < t.size() && (std::isdigit(static_cast<unsigned char>(t[end])) || t[end] == '.')) ++end;
  if (end == 0) return std::nullopt;
  double v = 0;
  try {
    std::size_t used = 0;
    v = std::stod(t.substr(0, end), &used);
    if (used != end) return std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
  std::string unit = t.substr(end);
  for (const char* suffix : {"IB", "B"}) {
    const std::string s = suffix;
    if (unit.size() > s.size() && unit.compare(unit.size() - s.size(), s.size(), s) == 0) {
      unit.resize(unit.size() - s.size());
      break;
    }
  }
  double scale = 1;
  if (unit.empty() || unit == "B") {
    scale = 1;
  } else if (unit == "K") {
    scale = 1024.0;
  } else if (unit == "M") {
    scale = 1024.0 * 1024;
  } else if (unit == "G") {
    scale = 1024.0 * 1024 * 1024;
  } else if (unit == "T") {
    scale = 1024.0 * 1024 * 1024 * 1024;
  } else {
    return std::nullopt;
  }
  const double bytes = v * scale;
  if (!std::isfinite(bytes) || bytes >= 1.8e19) return std::nullopt;
  return static_cast<std::uint64_t>(bytes);
}

std::string SceneEstimate::formatBytes(double bytes) {
  static const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (bytes >= 1024 && u < 6) {
    bytes /= 1024;
    ++u;
  }
  char buf[48];
  std::snprintf(buf, sizeof(buf), u == 0 ? "%.0f %s" : "%.3g %s", bytes, units[u]);
  return buf;
}

SceneEstimate::Bodies SceneEstimate::bodies(const json& doc, const Registry& registry) {
  Bodies out;
  if (!doc.is_object()) return out;
  auto list = doc.find("bodies");
  if (list == doc.end() || !list->is_array()) return out;
  int dimension = 3;
  if (auto d = doc.find("dimension"); d != doc.end() && d->is_number_integer() && d->get<long long>() == 2)
    dimension = 2;
  // A scratch evaluator: generator parameters may use the variables, and what they draw
  // here must not change the loader's random stream.
  Diagnostics scratch;
  Rng rng(0);
  Expression expr;
  expr.setRng(&rng);
  if (auto v = doc.find("variables"); v != doc.end()) VariableResolver(expr, scratch).resolve(*v, "/variables");
  ComponentFactory factory(registry, scratch, expr, dimension);
  for (std::size_t i = 0; i < list->size(); ++i) {
    const json& spec = (*list)[i];
    if (!spec.is_object() || !spec.contains("generate")) {
      ++out.count;
      continue;
    }
    const std::string ptr = "/bodies/" + std::to_string(i);
    json genSpec = spec;
    genSpec["type"] = spec["generate"];
    genSpec.erase("generate");
    genSpec.erase("body");
    std::shared_ptr<Generator> gen;
    try {
      gen = std::dynamic_pointer_cast<Generator>(factory.build(Kind::Generator, genSpec, ptr));
    } catch (const std::exception&) {
      gen = nullptr;  // the loader builds it again and reports what is wrong
    }
    if (!gen) continue;
    const long long n = gen->plannedBodies(dimension);
    if (n <= 0) continue;
    const auto un = static_cast<std::uint64_t>(n);
    out.count += un;
    if (un > out.largestCount) {
      out.largestCount = un;
      out.largestPointer = ptr;
    }
  }
  return out;
}

void SceneEstimate::checkBodies(const json& doc, const Registry& registry, const std::string& file,
                                const Limit& limit) {
  if (limit.bytes == 0) return;
  const Bodies b = bodies(doc, registry);
  const double need = static_cast<double>(b.count) * static_cast<double>(kBytesPerBody);
  if (need <= static_cast<double>(limit.bytes)) return;
  std::string msg = "the scene would make " + count(b.count) + " bodies";
  if (!b.largestPointer.empty()) msg += " (" + count(b.largestCount) + " from this generator)";
  msg += ", which need about " + formatBytes(need) + " (" + formatBytes(static_cast<double>(kBytesPerBody)) +
         " per body) before any contact exists, more than " + limit.what +
         "; lower the generator's body count, or raise --max-memory if the machine has the memory";
  throw InputError(file, b.largestPointer.empty() ? std::string("/bodies") : b.largestPointer, msg);
}

namespace {

struct CellHash {
  std::size_t operator()(const std::array<long long, 3>& c) const {
    std::uint64_t h = 1469598103934665603ull;
    for (long long v : c) {
      h ^= static_cast<std::uint64_t>(v);
      h *= 1099511628211ull;
      h ^= h >> 29;
    }
    return static_cast<std::size_t>(h);
  }
};

}  // namespace

SceneEstimate::Pairs SceneEstimate::pairs(const Scene& scene, double margin, std::uint64_t cap) {
  Pairs out;
  const auto& b = scene.bodies;
  std::vector<std::size_t> ids;
  Real rmax = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Real r = b.shape[i] ? b.shape[i]->boundingRadius() : Real(-1);
    if (!(r >= 0) || !std::isfinite(r) || !b.pos[i].allFinite()) continue;
    ids.push_back(i);
    rmax = std::max(rmax, r);
  }
  if (ids.size() < 2) return out;
  if (!(margin >= 0) || !std::isfinite(margin)) margin = 0;
  // Cells as wide as the largest enlarged box: every overlapping pair is in neighbouring cells.
  const double cell = 2 * (rmax + margin) > 0 ? 2 * (rmax + margin) : 1.0;
  auto cellOf = [cell](Real x) {
    const double c = std::floor(x / cell);
    return static_cast<long long>(std::clamp(c, -1e15, 1e15));
  };
  std::unordered_map<std::array<long long, 3>, std::vector<std::uint32_t>, CellHash> cells;
  cells.reserve(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const Vector3r& p = b.pos[ids[k]];
    cells[{cellOf(p.x()), cellOf(p.y()), cellOf(p.z())}].push_back(static_cast<std::uint32_t>(k));
  }
  // Polydisperse scenes put many small bodies in one cell; past this many tests the count
  // is left as a lower bound rather than let the check take longer than a run would.
  const double testBudget = 64.0 * static_cast<double>(ids.size()) + 8.0 * static_cast<double>(cap) + 1e7;
  double tests = 0;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const std::size_t i = ids[k];
    const Vector3r& p = b.pos[i];
    const Real ri = b.shape[i]->boundingRadius();
    const std::array<long long, 3> c = {cellOf(p.x()), cellOf(p.y()), cellOf(p.z())};
    for (long long dz = -1; dz <= 1; ++dz) {
      for (long long dy = -1; dy <= 1; ++dy) {
        for (long long dx = -1; dx <= 1; ++dx) {
          auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells.end()) continue;
          for (const std::uint32_t m : it->second) {
            if (m <= k) continue;
            tests += 1;
            const std::size_t j = ids[m];
            const Real rj = b.shape[j]->boundingRadius();
            const Vector3r d = (b.pos[j] - p).cwiseAbs();
            const Real reach = ri + rj + 2 * margin;
            if (d.x() < reach && d.y() < reach && d.z() < reach) {
              ++out.overlapping;
              if (d.squaredNorm() < (ri + rj) * (ri + rj)) ++out.touching;
              if (out.overlapping > cap) {
                out.complete = false;
                out.capped = true;
                return out;
              }
            }
          }
          if (tests > testBudget) {
            out.complete = false;
            return out;
          }
        }
      }
    }
  }
  return out;
}

void SceneEstimate::checkPairs(const Simulation& sim, const std::string& file, const Limit& limit) {
  if (limit.bytes == 0) return;
  const Scene& scene = sim.scene;
  const double bodyBytes = static_cast<double>(scene.bodies.size()) * static_cast<double>(kBytesPerBody);
  const double left = static_cast<double>(limit.bytes) - bodyBytes;
  // The collider's margin: 'verletDist' of the engine that has one (negative: a multiple
  // of the smallest bounding radius, as InsertionSortCollider documents it).
  double verlet = 0;
  if (sim.resolved.contains("engines") && sim.resolved["engines"].is_array()) {
    for (const auto& e : sim.resolved["engines"]) {
      if (e.is_object() && e.contains("verletDist") && e["verletDist"].is_number()) {
        verlet = e["verletDist"].get<double>();
        break;
      }
    }
  }
  if (verlet < 0) {
    Real rmin = std::numeric_limits<Real>::infinity();
    for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
      const Real r = scene.bodies.shape[i] ? scene.bodies.shape[i]->boundingRadius() : Real(-1);
      if (r > 0 && std::isfinite(r)) rmin = std::min(rmin, r);
    }
    verlet = std::isfinite(rmin) ? -verlet * rmin : 0;
  }
  const double perPair = static_cast<double>(kBytesPerPair);
  const auto cap = static_cast<std::uint64_t>(std::clamp(left / perPair, 0.0, 1.8e19));
  const Pairs p = pairs(scene, verlet, cap);
  const double need = bodyBytes + static_cast<double>(p.overlapping) * perPair +
                      static_cast<double>(p.touching) * static_cast<double>(kBytesPerTouch);
  if (need <= static_cast<double>(limit.bytes)) return;
  throw InputError(
      file, "/bodies",
      std::string(p.complete ? "" : "at least ") + count(p.overlapping) + " pairs of the " +
          count(scene.bodies.size()) + " bodies have overlapping bounds (" + count(p.touching) +
          " of them touch): their contacts and the bodies need " + (p.complete ? "about " : "more than ") +
          formatBytes(need) + ", more than " + limit.what +
          "; are the radii, the spacing or the box what you meant? (raise --max-memory if the machine has the "
          "memory)");
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "ConformanceHarness.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "sudodem/kernel/ComponentFactory.hpp"
#include "sudodem/kernel/Diagnostics.hpp"
#include "sudodem/kernel/Expression.hpp"

namespace sudodem::conformance {

namespace fs = std::filesystem;

ConformanceHarness::ConformanceHarness(const fs::path& pluginFile, const std::vector<fs::path>& searchPath,
                                       const fs::path& samplesFile) {
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(pluginFile, ec);
  if (!fs::is_regular_file(file)) throw InputError(pluginFile.string(), "", "the plugin file does not exist");
  // The plugin's own folder first, so that this very file is the one loaded.
  std::vector<fs::path> dirs = {file.parent_path()};
  dirs.insert(dirs.end(), searchPath.begin(), searchPath.end());
  kernel_.loadPlugins(Kernel::pluginSearchPath(dirs));
  for (const auto& r : kernel_.plugins().loaded()) {
    if (fs::weakly_canonical(r.file, ec) == file) plugin_ = r.name;
  }
  if (plugin_.empty()) {
    throw InputError(pluginFile.string(), "",
                     "not loaded: another plugin of the same name comes first in the search path, or the file is "
                     "not a SudoDEM plugin");
  }
  if (!samplesFile.empty()) {
    std::ifstream in(samplesFile);
    if (!in) throw InputError(samplesFile.string(), "", "cannot read the samples file");
    std::stringstream ss;
    ss << in.rdbuf();
    try {
      const auto doc = nlohmann::json::parse(ss.str());
      if (!doc.is_object() || (doc.contains("samples") && !doc["samples"].is_object())) {
        throw InputError(samplesFile.string(), "/samples", "expected {\"samples\": {\"<Type>\": {params...}}}");
      }
      std::vector<std::string> known;
      for (const auto& [n, t] : kernel_.registry().all()) known.push_back(n);
      std::vector<Problem> problems;
      const nlohmann::json samples = doc.contains("samples") ? doc["samples"] : nlohmann::json::object();
      for (const auto& [k, v] : samples.items()) {
        if (kernel_.registry().find(k) == nullptr) {
          // Every registered type would be too long a list: the suggestion alone.
          problems.push_back({samplesFile.string(), "/samples/" + pointerEscape(k),
                              unknownNameMessage("no registered type", k, "", known, std::vector<std::string>{}, "")});
        } else if (!v.is_object()) {
          problems.push_back(
              {samplesFile.string(), "/samples/" + pointerEscape(k), "expected an object of parameters"});
        }
      }
      if (!problems.empty()) throw InputError(problems);
      samples_ = samples;
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError(samplesFile.string(), "", std::string("not valid JSON: ") + e.what());
    }
  }
}

std::vector<const TypeInfo*> ConformanceHarness::types() const {
  std::vector<const TypeInfo*> out;
  for (const auto& [n, t] : kernel_.registry().all()) {
    if (t.plugin == plugin_) out.push_back(&t);
  }
  return out;
}

bool ConformanceHarness::hasSample(const std::string& type) const { return samples_.contains(type); }

nlohmann::json ConformanceHarness::spec(const std::string& type) const {
  nlohmann::json s = {{"type", type}};
  if (samples_.contains(type)) {
    for (const auto& [k, v] : samples_[type].items()) s[k] = v;
  }
  return s;
}

std::shared_ptr<Component> ConformanceHarness::build(Kind kind, const nlohmann::json& spec, nlohmann::json* filled,
                                                     std::string* problems) const {
  Diagnostics diag("conformance sample");
  Expression expr;
  ComponentFactory factory(kernel_.registry(), diag, expr);
  auto c = factory.build(kind, spec, "", filled);
  if (!diag.ok() && problems != nullptr) {
    for (const auto& p : diag.problems()) *problems += p.format() + "\n";
  }
  return diag.ok() ? c : nullptr;
}

std::vector<ConformanceHarness::Chain> ConformanceHarness::chainsFor(const TypeInfo& ig2) const {
  const Registry& reg = kernel_.registry();
  const auto geomLineage = reg.lineage(ig2.produces);
  std::vector<Chain> out;
  for (const TypeInfo* law : reg.ofKind(Kind::LawFunctor)) {
    if (law->dispatchTypes.size() != 2) continue;
    if (std::find(geomLineage.begin(), geomLineage.end(), law->dispatchTypes[0]) == geomLineage.end()) continue;
    const TypeInfo* best = nullptr;
    for (const TypeInfo* ip2 : reg.ofKind(Kind::PhysFunctor)) {
      const auto physLineage = reg.lineage(ip2->produces);
      if (std::find(physLineage.begin(), physLineage.end(), law->dispatchTypes[1]) == physLineage.end()) continue;
      // The law's own physics type exactly, and the plugin's own functors, first.
      const bool exact = ip2->produces == law->dispatchTypes[1];
      if (best == nullptr || (exact && best->produces != law->dispatchTypes[1]) ||
          (exact == (best->produces == law->dispatchTypes[1]) && ip2->plugin == plugin_ && best->plugin != plugin_)) {
        best = ip2;
      }
    }
    if (best != nullptr) out.push_back({best, law});
  }
  // The plugin's own laws first.
  std::stable_sort(out.begin(), out.end(), [&](const Chain& a, const Chain& b) {
    return (a.law->plugin == plugin_) > (b.law->plugin == plugin_);
  });
  return out;
}

std::string ConformanceHarness::concrete(Kind kind, const std::string& name) const {
  const Registry& reg = kernel_.registry();
  if (reg.find(kind, name) != nullptr) return name;
  // The plugin's own type first, then one the samples name (the sample author's choice
  // among other plugins' types: a Sphere, not a 2D-only Disk that also stands in for a
  // SphereShape), then any.
  std::string sampled, other;
  for (const TypeInfo* t : reg.ofKind(kind)) {
    const auto lin = reg.lineage(t->name);
    if (std::find(lin.begin(), lin.end(), name) == lin.end()) continue;
    if (t->plugin == plugin_) return t->name;
    if (sampled.empty() && hasSample(t->name)) sampled = t->name;
    if (other.empty()) other = t->name;
  }
  if (!sampled.empty()) return sampled;
  return other.empty() ? name : other;
}

}  // namespace sudodem::conformance

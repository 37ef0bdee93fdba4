// SPDX-License-Identifier: GPL-3.0-or-later
// sudodem-run: load plugins, read a scene, run it.

#include <fcntl.h>
#include <malloc.h>
#include <omp.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "sudodem/Abi.hpp"
#include "sudodem/Engine.hpp"
#include "sudodem/kernel/AtomicFile.hpp"
#include "sudodem/kernel/CheckpointFile.hpp"
#include "sudodem/kernel/ComponentFactory.hpp"
#include "sudodem/kernel/Diagnostics.hpp"
#include "sudodem/kernel/InteractionLoop.hpp"
#include "sudodem/kernel/JsonReader.hpp"
#include "sudodem/kernel/JsonSchemaExport.hpp"
#include "sudodem/kernel/Kernel.hpp"
#include "sudodem/kernel/SceneEstimate.hpp"
#include "sudodem/kernel/SceneLoader.hpp"
#include "sudodem/kernel/ThreadPolicy.hpp"

#include "ComponentDocs.hpp"
#include "ObservableWriter.hpp"
#include "ObservablesRecorder.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace sudodem;

namespace {

constexpr int kExitInput = 2;

std::string num17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string dumpFinal(const Scene& s) {
  std::string out;
  const auto& b = s.bodies;
  // Appended piecewise: GCC 12 reports a false -Wrestrict for " " + std::string&&.
  auto field = [&out](double v) {
    out += ' ';
    out += num17(v);
  };
  for (std::size_t i = 0; i < b.size(); ++i) {
    out += std::to_string(i);
    for (int k = 0; k < 3; ++k) field(b.pos[i][k]);
    for (int k = 0; k < 3; ++k) field(b.vel[i][k]);
    const auto& q = b.ori[i];
    field(q.w()), field(q.x()), field(q.y()), field(q.z());
    for (int k = 0; k < 3; ++k) field(b.angVel[i][k]);
    out += '\n';
  }
  return out;
}

/// Applies --set /json/pointer=value to the document (value is JSON, else a string). The
/// pointer names an existing value, a new key of an existing object, or "-" after an array
/// (RFC 6901's "past the end") to append: arrays are never padded with nulls.
void applySet(json& doc, const std::string& arg, const std::string& file) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || arg.empty() || arg[0] != '/') {
    std::string hint;
    if (eq != std::string::npos && !arg.empty() && arg[0] != '/') hint = " (did you mean '/" + arg + "'?)";
    throw InputError(file, "", "--set expects /json/pointer=value, not '" + arg + "'" + hint);
  }
  const std::string ptr = arg.substr(0, eq), text = arg.substr(eq + 1);
  json value;
  try {
    if (auto parsed = JsonReader::parseIfJson(text, "--set " + ptr))
      value = std::move(*parsed);
    else
      value = text;
  } catch (const InputError& e) {
    throw InputError(file, ptr, "--set value: " + e.problems().front().message);
  }
  json::json_pointer jp;
  try {
    jp = json::json_pointer(ptr);
  } catch (const json::exception& e) {
    // Without nlohmann's "[json.exception.parse_error.108] parse error: " prefix.
    std::string why = e.what();
    if (const auto k = why.find(": "); k != std::string::npos) why = why.substr(k + 2);
    throw InputError(file, "", "--set: '" + ptr + "' is not a JSON pointer (" + why + ")");
  }
  const json::json_pointer parentPtr = jp.parent_pointer();
  const std::string last = jp.back();
  const std::string parentText = parentPtr.to_string();
  const std::string parentName = parentText.empty() ? std::string("the document") : "'" + parentText + "'";
  if (!doc.contains(parentPtr)) {
    throw InputError(file, ptr,
                     "--set: nothing to set at this pointer: the scene has no " + parentName + " to hold it");
  }
  json& parent = doc.at(parentPtr);
  if (parent.is_object()) {
    parent[last] = std::move(value);
    return;
  }
  if (!parent.is_array()) {
    throw InputError(file, ptr,
                     "--set: " + parentName + " is " + jsonTypeName(parent) + ", which has no members to set");
  }
  if (last == "-") {
    parent.push_back(std::move(value));
    return;
  }
  const bool digits =
      !last.empty() && std::all_of(last.begin(), last.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits || (last.size() > 1 && last[0] == '0')) {
    throw InputError(file, ptr,
                     "--set: '" + last + "' is not an index of the array " + parentName + " (0, 1, ...; '-' appends)");
  }
  std::size_t index = 0;
  const auto [end, ec] = std::from_chars(last.data(), last.data() + last.size(), index);
  if (ec != std::errc() || end != last.data() + last.size() || index >= parent.size()) {
    throw InputError(file, ptr,
                     "--set: index " + last + " is past the end of " + parentName + ", which has " +
                         std::to_string(parent.size()) + (parent.size() == 1 ? " element" : " elements") + "; use " +
                         parentText + "/- to append (arrays are never padded)");
  }
  parent[index] = std::move(value);
}

/// The problems of `e` as problems of the file the user named (a resumed run's setup knows
/// only the scene stored in the checkpoint).
[[noreturn]] void rethrowInFile(const InputError& e, const std::string& file) {
  std::vector<Problem> ps = e.problems();
  for (auto& p : ps) p.file = file;
  throw InputError(ps);
}

std::string humanRate(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", v);
  return buf;
}

/// Every component type a resolved scene names, and what the dispatch picked: what a
/// regression scene covers (tests/regression checks that every registered type is covered).
void collectTypes(const json& v, std::set<std::string>& out) {
  if (v.is_object()) {
    for (const auto& [k, x] : v.items()) {
      if ((k == "type" || k == "generate") && x.is_string()) out.insert(x.get<std::string>());
      collectTypes(x, out);
    }
  } else if (v.is_array()) {
    for (const auto& x : v) collectTypes(x, out);
  } else if (v.is_string()) {
    // Functor lists may name types as plain strings; only registered names are kept later.
    out.insert(v.get<std::string>());
  }
}

/// What a stream of observables starts with: the run's provenance and the components it used.
json observablesHeader(const Kernel& kernel, const Simulation& sim, const std::string& sceneArg) {
  json prov = kernel.provenance(sim);
  prov.erase("scene");
  std::set<std::string> names;
  collectTypes(sim.resolved, names);
  const auto& f = sim.dispatcher.functors();
  for (const auto* list : {&f.bound, &f.geom, &f.phys, &f.law}) {
    for (const auto& c : *list) names.insert(c->typeName);
  }
  json components = json::array();
  for (const auto& n : names) {
    if (kernel.registry().find(n) != nullptr) components.push_back(n);
  }
  return {{"scene", sceneArg}, {"provenance", prov}, {"components", components}};
}

/// A run resumed into another output directory continues the files of the original one
/// (recorders cut them back to their length at the checkpoint and append): copies what
/// `to` does not have yet, checkpoints and temporaries left out.
void carryOutputsOver(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  if (!fs::is_directory(from, ec) || fs::equivalent(from, to, ec)) return;
  std::size_t files = 0;
  std::uintmax_t bytes = 0;
  for (auto it = fs::recursive_directory_iterator(from, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const fs::path rel = fs::relative(it->path(), from, ec);
    const std::string name = rel.filename().string();
    if (ec || it->path().extension() == ".sdck" || name.find(".tmp.") != std::string::npos) continue;
    const fs::path dst = to / rel;
    if (fs::exists(dst, ec)) continue;
    fs::create_directories(dst.parent_path(), ec);
    if (!fs::copy_file(it->path(), dst, ec)) {
      throw InputError(
          "--out", "",
          "cannot copy the earlier output " + it->path().string() + " to " + dst.string() + ": " + ec.message());
    }
    ++files;
    bytes += it->file_size(ec);
  }
  if (files > 0) {
    spdlog::info("copied {} earlier output file(s) ({} bytes) from {} to {}: the resumed run continues them", files,
                 bytes, from.string(), to.string());
  }
}

/// The interaction loops' functors: calls counted, time estimated from the sampled calls.
void printFunctorTiming(const Simulation& sim, double steps) {
  for (std::size_t i = 0; i < sim.scene.engines.size(); ++i) {
    const auto* il = dynamic_cast<const InteractionLoop*>(sim.scene.engines[i].get());
    if (il == nullptr || il->functorTiming().empty()) continue;
    std::printf("functors of engine %zu (calls counted; 1 contact in %lld timed, the total estimated from it):\n", i,
                InteractionLoop::kSampleEvery);
    std::printf("  %-4s %-40s %12s %10s %10s %9s %6s\n", "kind", "functor", "calls", "sampled", "est. [s]", "per call",
                "share");
    const double engine = sim.engineSeconds[i];
    double raw = 0;
    for (const auto& r : il->functorTiming()) raw += il->functorSeconds(r);
    // A sampled call also pays its counter reads and the cache misses that the untimed
    // loop overlaps with its neighbours' work: on a loaded host the estimates can exceed
    // the engine's own time, and are then scaled down to it.
    const double scale = raw > engine && raw > 0 ? engine / raw : 1.0;
    for (const auto& r : il->functorTiming()) {
      const char* kind = r.kind == 'G' ? "Ig2" : (r.kind == 'P' ? "Ip2" : "Law");
      const double t = scale * il->functorSeconds(r);
      std::printf("  %-4s %-40s %12lld %10lld %10.4f %7.1fns %5.1f%%\n", kind, r.functor->typeName.c_str(), r.calls,
                  r.sampledCalls, t, r.calls > 0 ? 1e9 * t / static_cast<double>(r.calls) : 0.0,
                  engine > 0 ? 100.0 * t / engine : 0.0);
    }
    // What the functors do not account for: the loop itself, dispatch, the force gather.
    const double rest = engine - scale * raw;
    std::printf("  %-4s %-40s %12s %10s %10.4f %7.2fus %5.1f%%\n", "", "(loop, dispatch, force gather)", "", "", rest,
                1e6 * rest / steps, engine > 0 ? 100.0 * rest / engine : 0.0);
    if (scale < 1.0) {
      std::printf("  (the sampled estimates summed to %.4f s, %.0f%% of the engine's time, and were scaled to it)\n",
                  raw, 100.0 * raw / engine);
    }
  }
}

/// Bytes held by the scene at the end of the run, from the containers' capacities; the
/// contacts' geometry and physics objects by their heap blocks.
void printMemory(const Simulation& sim) {
  const auto& b = sim.scene.bodies;
  auto bytes = [](const auto& v) { return static_cast<double>(v.capacity() * sizeof(v[0])); };
  double bodyArrays = bytes(b.pos) + bytes(b.vel) + bytes(b.angVel) + bytes(b.angMom) + bytes(b.force) +
                      bytes(b.torque) + bytes(b.inertia) + bytes(b.ori) + bytes(b.mass) + bytes(b.radius) +
                      bytes(b.blockedDOFs) + bytes(b.aspherical) + bytes(b.shape) + bytes(b.shapeType) +
                      bytes(b.material) + bytes(b.aabbMin) + bytes(b.aabbMax) + bytes(b.label) + bytes(b.color);
  for (const auto& l : b.label) {
    if (l.capacity() > 15) bodyArrays += static_cast<double>(l.capacity() + 1);
  }
  std::set<const Shape*> shapes;
  for (const auto& s : b.shape) shapes.insert(s.get());
  const auto& contacts = sim.scene.contacts;
  const double records = static_cast<double>(contacts.capacity() * sizeof(Contact));
  const double index = static_cast<double>(contacts.indexBytes());
  // A heap block is its usable size plus the allocator's 8-byte header.
  auto block = [](const void* p) {
    return p == nullptr ? 0.0 : static_cast<double>(malloc_usable_size(const_cast<void*>(p)) + 8);
  };
  double geomBytes = 0, physBytes = 0;
  std::size_t geoms = 0, physs = 0;
  for (const Contact& c : contacts) {
    if (c.geom) geomBytes += block(dynamic_cast<const void*>(c.geom.get())), ++geoms;
    if (c.phys) physBytes += block(dynamic_cast<const void*>(c.phys.get())), ++physs;
  }
  double engineBytes = 0;
  std::string engineNames;
  for (const auto& e : sim.scene.engines) {
    double v = 0;
    if (!e->attribute("memoryBytes", v)) continue;
    engineBytes += v;
    engineNames += (engineNames.empty() ? "" : ", ") + e->typeName;
  }
  const double nb = std::max<double>(1, static_cast<double>(b.size()));
  const double nc = std::max<double>(1, static_cast<double>(contacts.size()));
  std::printf("memory (from capacities, at the end of the run): %zu bodies, %zu contacts (%zu real)\n", b.size(),
              contacts.size(), physs);
  std::printf("  %-44s %14s %12s\n", "", "bytes", "per unit");
  auto row = [](const char* what, double v, double per, const char* unit) {
    std::printf("  %-44s %14.0f %10.1f B/%s\n", what, v, per, unit);
  };
  row("body arrays (state, shape pointers, bounds)", bodyArrays, bodyArrays / nb, "body");
  std::printf("  %-44s %14s (%zu distinct; their size is the plugin's, not counted)\n", "shape objects", "-",
              shapes.size());
  row("contact records", records, records / nc, "contact");
  row("contact index (pair -> record)", index, index / nc, "contact");
  row("contact geometry (heap blocks)", geomBytes, geoms > 0 ? geomBytes / static_cast<double>(geoms) : 0, "real");
  row("contact physics (heap blocks)", physBytes, physs > 0 ? physBytes / static_cast<double>(physs) : 0, "real");
  const std::string coll = "engines' own (" + (engineNames.empty() ? std::string("none report") : engineNames) + ")";
  row(coll.c_str(), engineBytes, engineBytes / nb, "body");
  const double contactSum = records + index + geomBytes + physBytes;
  const double total = bodyArrays + contactSum + engineBytes;
  row("contacts together", contactSum, contactSum / nc, "contact");
  row("total", total, total / nb, "body");
  // The allocator's own figure, shapes and everything else included.
  const struct mallinfo2 mi = mallinfo2();
  const double heap = static_cast<double>(mi.uordblks + mi.hblkhd);
  row("heap in use (malloc, whole process)", heap, heap / nb, "body");
}

void printTiming(const Simulation& sim, double wall) {
  std::printf("%-4s %-28s %10s %12s %10s %6s\n", "#", "engine", "runs", "total [s]", "per step", "share");
  double sum = 0;
  for (double t : sim.engineSeconds) sum += t;
  const double steps = std::max<long long>(1, sim.scene.iter);
  for (std::size_t i = 0; i < sim.scene.engines.size(); ++i) {
    const auto& e = *sim.scene.engines[i];
    std::string name = e.typeName + (e.label.empty() ? "" : " (" + e.label + ")");
    std::printf("%-4zu %-28s %10lld %12.4f %8.2fus %5.1f%%\n", i, name.c_str(), sim.engineRuns[i], sim.engineSeconds[i],
                1e6 * sim.engineSeconds[i] / steps, sum > 0 ? 100.0 * sim.engineSeconds[i] / sum : 0.0);
  }
  std::printf("     %-28s %10s %12.4f (engines), %.4f (wall)\n", "total", "", sum, wall);
  printFunctorTiming(sim, steps);
  printMemory(sim);
  // The functors' own counters (their declared read-only attributes): how often a contact
  // search took a fallback, for instance, which a timing alone would not show.
  const auto& f = sim.dispatcher.functors();
  bool header = false;
  for (const auto* list : {&f.bound, &f.geom, &f.phys, &f.law}) {
    for (const auto& c : *list) {
      if (c == nullptr || c->declaration == nullptr || c->declaration->attributeDocs().empty()) continue;
      if (!header) std::printf("functor counters (over the whole run):\n");
      header = true;
      std::string line = "  " + c->typeName + ":";
      for (const auto& [name, doc] : c->declaration->attributeDocs()) {
        double v = 0;
        if (!c->attribute(name, v)) continue;
        char buf[64];
        std::snprintf(buf, sizeof buf, " %s %.15g", name.c_str(), v);
        line += buf;
      }
      std::printf("%s\n", line.c_str());
    }
  }
}

constexpr const char* kVtkPlugin = "output-vtk";

/// The engine --vtk runs once after the run: the output-vtk plugin's VTKRecorder, built
/// through the registry by name (the kernel knows no plugin's headers).
std::shared_ptr<Engine> finalStateWriter(const Kernel& kernel, const std::string& dir) {
  if (kernel.registry().find(Kind::Engine, "VTKRecorder") == nullptr) {
    throw InputError("--vtk", "",
                     std::string("needs the VTKRecorder of the ") + kVtkPlugin +
                         " plugin, which is not in the plugin path (sudodem-run --plugins lists what is)");
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw InputError("--vtk", "",
                     "cannot create the directory '" + dir + "': " + (ec ? ec.message() : "not a directory"));
  }
  Diagnostics diag("--vtk");
  Expression expr;
  ComponentFactory factory(kernel.registry(), diag, expr);
  const json spec = {{"type", "VTKRecorder"}, {"fileBase", (fs::absolute(dir) / "final").string()}};
  auto built = factory.build(Kind::Engine, spec, "");
  diag.throwIfAny();
  auto engine = std::dynamic_pointer_cast<Engine>(built);
  if (!engine) throw std::logic_error("VTKRecorder is not an engine");
  return engine;
}

/// Formats seconds as 1h02m03s, 2m03s or 3.4s.
std::string humanDuration(double s) {
  char buf[48];
  if (s >= 3600) {
    const auto t = static_cast<long long>(s + 0.5);
    std::snprintf(buf, sizeof buf, "%lldh%02lldm%02llds", t / 3600, t / 60 % 60, t % 60);
  } else if (s >= 60) {
    const auto t = static_cast<long long>(s + 0.5);
    std::snprintf(buf, sizeof buf, "%lldm%02llds", t / 60, t % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%.1fs", s);
  }
  return buf;
}

/// The progress of a run whose stderr is not a terminal (nohup, a batch system): a log
/// line every `period` seconds of wall time, so that a long run is not silent.
class ProgressLog {
 public:
  ProgressLog(double period, bool lengthKnown)
      : period_(period), lengthKnown_(lengthKnown), start_(std::chrono::steady_clock::now()), last_(start_) {}
  void operator()(const Simulation& s, long long done, long long total) {
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_).count() < period_) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double stepsPerSecond = elapsed > 0 ? static_cast<double>(done) / elapsed : 0;
    const double particles = static_cast<double>(s.movableBodies());
    std::string line = "step " + std::to_string(s.scene.iter);
    const bool known = lengthKnown_ && total > 0 && total < LLONG_MAX && total >= done;
    if (known) {
      char pct[32];
      std::snprintf(pct, sizeof pct, " (%.1f%%)", 100.0 * static_cast<double>(done) / static_cast<double>(total));
      line += " of " + std::to_string(s.scene.iter - done + total) + pct;
    }
    char t[64];
    std::snprintf(t, sizeof t, ", t = %.6g s", s.scene.time);
    line += t;
    line += ", " + humanRate(stepsPerSecond * particles) + " particle-steps/s";
    if (known && stepsPerSecond > 0) {
      line += ", ETA " + humanDuration(static_cast<double>(total - done) / stepsPerSecond);
    }
    spdlog::info("{}", line);
  }

 private:
  double period_;
  bool lengthKnown_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sudodem-run: run a SudoDEM-NG scene (discrete element method for non-spherical particles)"};
  app.set_version_flag("--version", std::string("sudodem-run ") + kernelVersion() + " (" + kernelVcsId() +
                                        ", plugin ABI " + std::to_string(kernelAbiMajor()) + "." +
                                        std::to_string(kernelAbiMinor()) + ")");
  std::string sceneArg, outDir, dumpFile, describe, resumeArg, finalCheckpoint, observablesFile;
  std::string docsDir, docsCheckDir, maxMemoryArg, vtkDir;
  double progressSeconds = 30;
  long long observeEvery = 1;
  int observablesFd = -1;
  std::string listKind;
  int threads = 0;  // 0: not given (ThreadPolicy::defaultCount)
  bool fixedThreads = false;
  long long iterations = -1;
  std::vector<std::string> sets, pluginPaths;
  bool check = false, schema = false, dispatch = false, plugins = false, timing = false, quiet = false;
  int verbose = 0;
  app.add_option("scene", sceneArg, "scene file (JSON)");
  app.add_option("--resume", resumeArg,
                 "continue the run saved in a checkpoint (.sdck); it holds the scene, so none is given");
  app.add_option("--out", outDir, "output directory (default out/<scene-stem>/)");
  app.add_option("--threads", threads,
                 "OpenMP threads, at most (default: OMP_NUM_THREADS if set, else the cores available to the process); "
                 "results are identical for any count")
      ->check(CLI::Range(1, 1024));
  app.add_flag("--fixed-threads", fixedThreads,
               "run every step with exactly --threads threads (default: time the steps now and then with fewer, down "
               "to 1, and use the fastest count, which a core busy with another process can make fewer)");
  app.add_option(
         "--iterations", iterations,
         "run this many steps instead of the scene's 'run' (with stages: at most this many; with --resume: this "
         "many more, also past the end of a finished run)")
      ->check(CLI::NonNegativeNumber);
  // One value per occurrence: a repeatable option must not swallow the scene file.
  app.add_option("--set", sets, "override a scene value: /json/pointer=value (repeatable)")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  app.add_option("--max-memory", maxMemoryArg,
                 "refuse (exit 2) a scene whose bodies and contacts are estimated to need more memory than SIZE "
                 "(4G, 512M, 100000 bytes, or 'unlimited'; default: the available memory, MemAvailable)");
  app.add_flag("--check", check, "validate the scene (and its dispatch tables) without running it");
  auto* listOpt =
      app.add_option("--list", listKind, "list registered components (optionally of one kind)")->expected(0, 1);
  app.add_option("--describe", describe, "describe a component type and its parameters");
  app.add_flag("--schema", schema, "print the JSON Schema of scenes with every registered component");
  app.add_option("--component-docs", docsDir,
                 "write or update DIR/<Type>.md for every registered type and DIR/README.md (only the generated "
                 "blocks change)");
  app.add_option("--component-docs-check", docsCheckDir,
                 "exit 1 if a page of DIR is missing or its generated block differs from the registry");
  app.add_flag("--dispatch", dispatch, "print the functors the dispatch tables picked for the scene");
  app.add_flag("--plugins", plugins, "list loaded plugins with name, version, VCS id and file");
  app.add_option("--plugin-path", pluginPaths, "directory searched first for plugins (repeatable)")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  app.add_option("--checkpoint-final", finalCheckpoint,
                 "write a checkpoint of the state at the end of the run (relative to the current directory)");
  app.add_option("--dump-final", dumpFile, "write the final state: id pos vel ori angVel per body, 17 digits");
  app.add_option("--vtk", vtkDir,
                 "write the final state as VTK files for ParaView into DIR (DIR/final-<kind>.pvd; relative to the "
                 "current directory; the output-vtk plugin's VTKRecorder, the scene is not changed)");
  app.add_option("--progress", progressSeconds,
                 "when stderr is not a terminal, log a progress line (step, simulated time, particle-steps/s, ETA) "
                 "every this many seconds of wall time (default 30; 0: never)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--dump-observables", observablesFile,
                 "write per-body state and forces, contact count, kinetic energy and contact stress as JSON "
                 "(what sudodem-compare compares)");
  app.add_option("--observables-fd", observablesFd,
                 "write the observables as binary records to this open file descriptor, sample by sample (how "
                 "sudodem-compare reads a run)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--observe-every", observeEvery,
                 "with --dump-observables / --observables-fd: sample every this many steps (default 1)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--timing", timing, "report the time spent in each engine");
  app.add_flag("-v,--verbose", verbose, "more log output (repeat for debug)");
  app.add_flag("-q,--quiet", quiet, "only errors");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitInput;
  }

  std::string threadSource = "--threads";
  if (threads == 0) {
    const auto d = ThreadPolicy::defaultCount();
    threads = d.threads;
    threadSource = d.source;
  }
  // Only a run with several threads waits at barriers; the variable must be set before
  // libgomp loads, hence the new process (it sees the variable set and goes on here).
  const bool runs = !sceneArg.empty() || !resumeArg.empty();
  if (threads > 1 && runs) ThreadPolicy::reexecWithSpinCount(argv);

  auto logger = spdlog::stderr_color_mt("sudodem");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("%^%l%$: %v");
  spdlog::set_level(
      quiet ? spdlog::level::err
            : (verbose >= 2 ? spdlog::level::trace : (verbose == 1 ? spdlog::level::debug : spdlog::level::info)));

  try {
    Kernel kernel;
    std::vector<fs::path> explicitDirs(pluginPaths.begin(), pluginPaths.end());
    for (const auto& d : explicitDirs) {
      if (!fs::is_directory(d)) throw InputError("--plugin-path", "", "'" + d.string() + "' is not a directory");
    }

    // The scene may restrict which plugins load, so read it first.
    json doc, ckpt;
    const bool resuming = !resumeArg.empty();
    if (resuming) {
      if (!sceneArg.empty())
        throw InputError(sceneArg, "", "give either a scene or --resume CHECKPOINT (the checkpoint holds its scene)");
      if (!sets.empty()) throw InputError(resumeArg, "", "--set cannot change a resumed run");
      ckpt = CheckpointFile::read(resumeArg);
      sceneArg = resumeArg;
      doc = ckpt["scene"];
    }
    const bool haveScene = !sceneArg.empty();
    if (haveScene && !resuming) {
      doc = SceneLoader::readFile(sceneArg);
      for (const auto& s : sets) applySet(doc, s, sceneArg);
    }
    std::set<std::string> only;
    if (haveScene && doc.is_object() && doc.contains("plugins") && doc["plugins"].is_array()) {
      for (const auto& p : doc["plugins"]) {
        if (p.is_string()) only.insert(p.get<std::string>());
      }
      // --vtk is written by a plugin the scene need not name.
      if (!vtkDir.empty() && !only.empty()) only.insert(kVtkPlugin);
    }
    const auto searchPath = Kernel::pluginSearchPath(explicitDirs);
    kernel.loadPlugins(searchPath, only);
    if (!only.empty()) {
      std::vector<std::string> available;
      for (const auto& dir : searchPath) {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(dir, ec)) {
          const std::string f = e.path().filename().string();
          if (f.rfind("libsudodem_", 0) == 0 && e.path().extension() == ".so") {
            available.push_back(e.path().stem().string().substr(11));
          }
        }
      }
      std::vector<Problem> missing;
      for (std::size_t i = 0; i < doc["plugins"].size(); ++i) {
        const auto& p = doc["plugins"][i];
        if (!p.is_string() || kernel.plugins().find(p.get<std::string>())) continue;
        missing.push_back({sceneArg, "/plugins/" + std::to_string(i),
                           unknownNameMessage("no plugin", p.get<std::string>(), " in the plugin path", available,
                                              "available", "(the plugin path holds no plugins)")});
      }
      if (!missing.empty()) throw InputError(missing);
    }

    if (plugins) {
      std::printf("%-16s %-10s %-20s %s\n", "plugin", "version", "vcs id", "file");
      std::printf("%-16s %-10s %-20s %s\n", "core", kernelVersion(), kernelVcsId(), "(kernel)");
      for (const auto& r : kernel.plugins().loaded()) {
        std::printf("%-16s %-10s %-20s %s\n", r.name.c_str(), r.version.c_str(), r.vcsId.c_str(), r.file.c_str());
        std::printf("%-16s   %s\n", "", r.description.c_str());
      }
    }
    if (listOpt->count() > 0) {
      std::vector<Kind> kinds = {Kind::Shape,       Kind::Material,    Kind::BoundFunctor,
                                 Kind::GeomFunctor, Kind::PhysFunctor, Kind::LawFunctor,
                                 Kind::Engine,      Kind::Generator,   Kind::Action};
      if (!listKind.empty()) {
        std::vector<std::string> names;
        std::vector<Kind> match;
        for (Kind k : kinds) {
          names.push_back(kindName(k));
          if (editDistance(kindName(k), listKind) == 0) match.push_back(k);
        }
        if (match.empty()) {
          throw InputError("--list", "", unknownNameMessage("unknown component kind", listKind, "", names, "kinds"));
        }
        kinds = match;
      }
      for (Kind k : kinds) {
        for (const TypeInfo* t : kernel.registry().ofKind(k)) {
          std::string first = t->doc.substr(0, t->doc.find('.'));
          std::printf("%-13s %-44s %-14s %s\n", kindName(k), t->name.c_str(), t->plugin.c_str(), first.c_str());
        }
      }
    }
    if (!describe.empty()) {
      const TypeInfo* t = kernel.registry().find(describe);
      if (t == nullptr) {
        std::vector<std::string> names;
        for (const auto& [n, ti] : kernel.registry().all()) names.push_back(n);
        throw InputError("--describe", "",
                         unknownNameMessage("unknown type", describe, "", names, std::vector<std::string>{}, "",
                                            "(sudodem-run --list shows every type)"));
      }
      std::fputs(describeType(*t).c_str(), stdout);
    }
    if (schema) std::printf("%s\n", sceneJsonSchema(kernel.registry()).dump(2).c_str());
    if (!docsDir.empty()) {
      for (const auto& f : ComponentDocs(kernel.registry()).update(docsDir)) std::printf("updated %s\n", f.c_str());
    }
    if (!docsCheckDir.empty()) {
      const auto problems = ComponentDocs(kernel.registry()).check(docsCheckDir);
      for (const auto& p : problems) std::printf("%s\n", p.c_str());
      if (!problems.empty()) {
        std::printf("%zu page(s) disagree with the registry; regenerate with sudodem-run --component-docs %s\n",
                    problems.size(), docsCheckDir.c_str());
        return 1;
      }
    }
    if (!haveScene) {
      if (plugins || listOpt->count() > 0 || !describe.empty() || schema || !docsDir.empty() || !docsCheckDir.empty())
        return 0;
      std::fputs(app.help().c_str(), stderr);
      return kExitInput;
    }

    // Too large a scene is refused before it is built: its bodies from the generators'
    // plans, then, once the bodies exist, the contacts their bounds make.
    SceneEstimate::Limit limit;
    if (!maxMemoryArg.empty()) {
      const auto bytes = SceneEstimate::parseSize(maxMemoryArg);
      if (!bytes) {
        throw InputError("--max-memory", "",
                         "expects a size such as 4G, 512M, 100000 (bytes) or 'unlimited', not '" + maxMemoryArg + "'");
      }
      limit = {*bytes, "--max-memory " + maxMemoryArg};
    } else if (const auto avail = SceneEstimate::availableMemory()) {
      limit = {*avail, "the available memory (" + SceneEstimate::formatBytes(static_cast<double>(*avail)) +
                           ", MemAvailable; --max-memory sets the limit)"};
    }
    if (!resuming) SceneEstimate::checkBodies(doc, kernel.registry(), sceneArg, limit);
    auto sim = resuming ? kernel.resume(ckpt, sceneArg) : kernel.loadScene(doc, sceneArg);
    // Built before the run, so that a missing plugin or a bad directory is reported before
    // hours of stepping rather than after.
    std::shared_ptr<Engine> vtkWriter;
    if (!vtkDir.empty() && !check && !dispatch) vtkWriter = finalStateWriter(kernel, vtkDir);
    SceneEstimate::checkPairs(*sim, sceneArg, limit);
    std::string savedOutputDir;
    if (resuming) {
      if (ckpt.contains("outputDir") && ckpt["outputDir"].is_string())
        savedOutputDir = ckpt["outputDir"].get<std::string>();
      ckpt = json();  // the body arrays and contact records are in the simulation now
    }
    sim->scene.threads = threads;
    sim->timing = timing;
    omp_set_dynamic(0);
    omp_set_num_threads(threads);
    if (threads > 1 && !fixedThreads) sim->adaptiveThreads = std::make_unique<AdaptiveThreads>(threads);
    if (!check && !dispatch) {
      const char* wait = std::getenv("OMP_WAIT_POLICY");
      const char* spin = std::getenv("GOMP_SPINCOUNT");
      spdlog::info("{} thread{} ({}{}){}", threads, threads == 1 ? "" : "s", threadSource,
                   threads > 1 && !fixedThreads ? "; fewer while they are slower, --fixed-threads: never" : "",
                   threads == 1      ? std::string()
                   : wait != nullptr ? std::string("; OMP_WAIT_POLICY=") + wait
                   : spin != nullptr ? std::string("; GOMP_SPINCOUNT=") + spin
                                     : std::string());
    }
    if (iterations >= 0 && resuming) {
      // N more steps, whether or not the saved run had reached its end: the run's end moves
      // to here + N, so that a checkpoint written on the way resumes to the same end.
      sim->maxSteps = iterations;
      if (iterations > 0 && sim->stages.empty()) {
        sim->limit.iterations = sim->position.runSteps + iterations;
        sim->limit.time = -1;
        sim->resolved["run"] = {{"iterations", sim->limit.iterations}};
      }
      if (iterations > 0) sim->extendPastStages = true;
    } else if (iterations >= 0 && !sim->stages.empty()) {
      sim->maxSteps = iterations;
    } else if (iterations >= 0) {
      sim->limit.iterations = iterations;
      sim->limit.time = -1;
      sim->resolved["run"] = {{"iterations", iterations}};
    }
    if (dispatch) std::fputs(sim->dispatcher.describe(sim->scene).c_str(), stdout);
    if (check) {
      // Engines check what needs the whole scene (recorder columns naming bodies) in
      // setup(); give them a scratch output directory that is removed afterwards.
      const fs::path scratch = fs::temp_directory_path() / ("sudodem-check-" + std::to_string(::getpid()));
      fs::create_directories(scratch);
      sim->scene.outputDir = scratch;
      try {
        sim->setup();
      } catch (const InputError& e) {
        fs::remove_all(scratch);
        rethrowInFile(e, sceneArg);
      }
      fs::remove_all(scratch);
      if (!quiet)
        std::printf("%s: OK (%zu bodies, %zu materials, %zu engines)\n", sceneArg.c_str(), sim->scene.bodies.size(),
                    sim->scene.materials.size(), sim->scene.engines.size());
      return 0;
    }
    if (dispatch) return 0;

    fs::path out = outDir.empty() ? fs::path("out") / fs::path(sceneArg).stem() : fs::path(outDir);
    // A resumed run writes where the original did (its recorders append to those files).
    if (resuming && outDir.empty() && !savedOutputDir.empty()) out = savedOutputDir;
    {
      std::error_code ec;
      fs::create_directories(out, ec);
      if (ec || !fs::is_directory(out)) {
        throw InputError(
            "--out", "",
            "cannot create the output directory '" + out.string() + "': " + (ec ? ec.message() : "not a directory"));
      }
      if (::access(out.c_str(), W_OK) != 0) {
        throw InputError("--out", "", "the output directory '" + out.string() + "' is not writable");
      }
    }
    sim->scene.outputDir = out;
    if (resuming && !savedOutputDir.empty()) carryOutputsOver(savedOutputDir, out);
    // Each sample goes out as it is taken: a long run is never held in memory.
    std::vector<std::unique_ptr<ObservableWriter>> observed;
    if (observablesFd >= 0) {
      if (::fcntl(observablesFd, F_GETFD) < 0) {
        throw InputError("--observables-fd", "", std::to_string(observablesFd) + " is not an open file descriptor");
      }
      observed.push_back(std::make_unique<ObservableWriter>(observablesFd));
    }
    if (!observablesFile.empty()) observed.push_back(std::make_unique<ObservableWriter>(fs::path(observablesFile)));
    if (!observed.empty()) {
      // Last in the list: it sees the state after every engine of the step ran.
      auto observer = std::make_shared<ObservablesRecorder>(observeEvery, [&](const ObservableSample& s) {
        for (auto& w : observed) w->sample(s);
      });
      sim->scene.engines.push_back(observer);
      sim->outputEngines.push_back(observer.get());
    }
    try {
      sim->setup();
    } catch (const InputError& e) {
      rethrowInFile(e, sceneArg);
    }
    // A resumed run keeps the original provenance.json and adds its own.
    const std::string provName =
        resuming ? "provenance-resumed-" + std::to_string(sim->scene.iter) + ".json" : std::string("provenance.json");
    writeFileAtomically(out / provName, kernel.provenance(*sim).dump(2) + "\n");
    if (!observed.empty()) {
      const json header = observablesHeader(kernel, *sim, sceneArg);
      for (auto& w : observed) w->header(header);
    }

    const bool tty = !quiet && ::isatty(STDERR_FILENO);
    // Known when every stage ends after a number of steps or an amount of time (an event
    // may still end one sooner: the ETA is then an upper bound).
    const bool lengthKnown = std::all_of(sim->stages.begin(), sim->stages.end(),
                                         [](const Stage& st) { return st.iterations >= 0 || st.time >= 0; });
    ProgressLog progressLog(progressSeconds, lengthKnown);
    const auto t0 = std::chrono::steady_clock::now();
    auto lastPrint = t0;
    Simulation::Progress progress;
    if (tty) {
      progress = [&](const Simulation& s, long long done, long long total) {
        const auto now = std::chrono::steady_clock::now();
        if (now - lastPrint < std::chrono::milliseconds(250) && done != total) return;
        lastPrint = now;
        const double el = std::chrono::duration<double>(now - t0).count();
        const double rate = el > 0 ? static_cast<double>(done) / el : 0;
        const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0;
        std::fprintf(stderr, "\rstep %lld/%lld (%5.1f%%)  %s steps/s  ETA %.0f s   ", s.scene.iter, total,
                     total > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0,
                     humanRate(rate).c_str(), eta);
        if (done == total) std::fputc('\n', stderr);
      };
    } else if (!quiet && progressSeconds > 0) {
      progress = [&](const Simulation& s, long long done, long long total) { progressLog(s, done, total); };
    }
    long long steps = 0;
    try {
      steps = sim->run(progress);
    } catch (const BlowUpError& e) {
      if (tty) std::fputc('\n', stderr);
      // The recorders close what they hold: the steps before the bad one. The final-state
      // outputs are not written: the state is not finite (keeping a copy of the last good
      // one would cost a copy of every body each step).
      sim->finish();
      const int rc = reportFatal(e);
      std::string skipped;
      for (const auto& [given, name] :
           {std::pair{!dumpFile.empty(), "--dump-final"}, std::pair{!finalCheckpoint.empty(), "--checkpoint-final"},
            std::pair{!observablesFile.empty(), "--dump-observables"}}) {
        if (given) skipped += std::string(skipped.empty() ? "" : ", ") + name;
      }
      std::fprintf(stderr, "note: the outputs in %s hold the steps before step %lld%s\n", out.string().c_str(),
                   e.step(), skipped.empty() ? "" : ("; not written: " + skipped).c_str());
      return rc;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!finalCheckpoint.empty()) CheckpointFile::write(finalCheckpoint, *sim);
    sim->finish();
    if (!dumpFile.empty()) writeFileAtomically(dumpFile, dumpFinal(sim->scene));
    if (vtkWriter) {
      vtkWriter->setup(sim->scene);
      vtkWriter->run(sim->scene);
      vtkWriter->finish(sim->scene);
      spdlog::info("wrote the final state as VTK files to {}", vtkDir);
    }
    for (auto& w : observed) w->end(steps);
    const auto particles = sim->movableBodies();
    if (!quiet) {
      std::printf("%s: %lld steps, %zu particles, %.3f s, %s particle-steps/s (%d thread%s)\n", sceneArg.c_str(), steps,
                  particles, wall,
                  humanRate(wall > 0 ? static_cast<double>(steps) * static_cast<double>(particles) / wall : 0).c_str(),
                  threads, threads == 1 ? "" : "s");
      if (sim->adaptiveThreads) {
        if (const auto used = sim->adaptiveThreads->summary(); !used.empty()) spdlog::info("steps run with {}", used);
      }
    }
    if (timing) printTiming(*sim, wall);
    return 0;
  } catch (const std::exception& e) {
    return reportFatal(e);
  }
}

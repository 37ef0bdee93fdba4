// SPDX-License-Identifier: GPL-3.0-or-later
// sudodem-compare: run a scene and compare its observables with a regression reference,
// or run it with two plugin directories and compare the two runs.

#include <fcntl.h>
#include <pwd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sudodem/kernel/AtomicFile.hpp"
#include "sudodem/kernel/Diagnostics.hpp"

#include "ObservableComparison.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace sudodem;

namespace {

constexpr int kExitDifferent = 1;
constexpr int kExitInput = 2;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

json readJson(const std::string& file, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(file, "", what + " does not exist or is not a file");
  try {
    return json::parse(slurp(file));
  } catch (const json::parse_error& e) {
    throw InputError(file, "", what + " is not valid JSON: " + e.what());
  }
}

/// The sudodem-run next to this executable (staged build/bin or installed bin).
fs::path defaultRunExecutable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) return self.parent_path() / "sudodem-run";
  return "sudodem-run";
}

/// Runs sudodem-run in a child process, so that two builds of one plugin (same file name)
/// never share an address space. Output goes to `log`; returns the exit status.
int runChild(const fs::path& exe, const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> argv = {exe.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot start " + exe.string());
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::close(fd);
    }
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    ::execv(cargv[0], cargv.data());
    std::fprintf(stderr, "cannot run %s\n", cargv[0]);
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

struct RunSpec {
  std::string name;  ///< "A", "B", "run"
  std::vector<std::string> pluginPaths;
};

struct Options {
  fs::path runExe;
  std::string scene;
  long long steps = -1;
  long long every = 1;
  std::vector<std::string> sets;
  fs::path work;
};

/// Runs the scene once and returns its observables document; InputError (status 2) if
/// sudodem-run refuses the input, runtime_error if it fails otherwise.
json observe(const Options& o, const RunSpec& spec) {
  const fs::path dir = o.work / spec.name;
  fs::create_directories(dir);
  const fs::path obs = dir / "observables.json", log = dir / "sudodem-run.log";
  std::vector<std::string> args = {o.scene,
                                   "-q",
                                   "--threads",
                                   "1",
                                   "--out",
                                   (dir / "out").string(),
                                   "--dump-observables",
                                   obs.string(),
                                   "--observe-every",
                                   std::to_string(o.every)};
  for (const auto& p : spec.pluginPaths) args.insert(args.end(), {"--plugin-path", p});
  if (o.steps >= 0) args.insert(args.end(), {"--iterations", std::to_string(o.steps)});
  for (const auto& s : o.sets) args.insert(args.end(), {"--set", s});
  const int rc = runChild(o.runExe, args, log);
  const std::string text = slurp(log);
  if (rc == kExitInput) {
    // sudodem-run has already named the file, the JSON pointer and the nearest names.
    std::fputs(text.c_str(), stderr);
    const std::string which = spec.name == "run" ? "" : " of run " + spec.name;
    throw InputError(o.scene, "", "sudodem-run refused the input" + which + " (messages above)");
  }
  if (rc != 0) {
    std::fputs(text.c_str(), stderr);
    throw std::runtime_error("the run " + spec.name + " (" + o.runExe.string() + ") failed with status " +
                             std::to_string(rc));
  }
  return readJson(obs.string(), "the observables of run " + spec.name);
}

/// One line per plugin (and the kernel): version, VCS id, start of the SHA-256.
std::map<std::string, std::string> manifestLines(const json& provenance) {
  std::map<std::string, std::string> m;
  auto line = [](const json& j) {
    std::string s = j.value("version", "?") + "  " + j.value("vcsId", "?");
    if (j.contains("sha256")) s += "  " + j["sha256"].get<std::string>().substr(0, 16);
    return s;
  };
  if (provenance.contains("kernel")) m["(kernel)"] = line(provenance["kernel"]);
  if (provenance.contains("plugins")) {
    for (const auto& p : provenance["plugins"]) m[p.value("name", "?")] = line(p);
  }
  return m;
}

void printManifests(const std::string& nameA, const json& provA, const std::string& nameB, const json& provB) {
  const auto a = manifestLines(provA), b = manifestLines(provB);
  std::map<std::string, int> all;
  for (const auto& [k, v] : a) all[k] = 0;
  for (const auto& [k, v] : b) all[k] = 0;
  std::printf("%-16s %-48s %-48s %s\n", "plugin", nameA.c_str(), nameB.c_str(), "");
  for (const auto& [k, unused] : all) {
    const std::string va = a.count(k) ? a.at(k) : "(not loaded)", vb = b.count(k) ? b.at(k) : "(not loaded)";
    std::printf("%-16s %-48s %-48s %s\n", k.c_str(), va.c_str(), vb.c_str(), va == vb ? "same" : "DIFFERS");
  }
  // Full file paths only where the builds differ, to tell the user which files were run.
  if (provA.contains("plugins") && provB.contains("plugins")) {
    for (const auto& pa : provA["plugins"]) {
      for (const auto& pb : provB["plugins"]) {
        if (pa.value("name", "") == pb.value("name", "") && pa.value("sha256", "") != pb.value("sha256", "")) {
          std::printf("  %s: %s: %s\n  %*s  %s: %s\n", pa.value("name", "").c_str(), nameA.c_str(),
                      pa.value("file", "").c_str(), static_cast<int>(pa.value("name", "").size()), "", nameB.c_str(),
                      pb.value("file", "").c_str());
        }
      }
    }
  }
  std::printf("\n");
}

/// --tol FIELD.rtol=X, FIELD.atol=X, or rtol=X / atol=X for every field.
void applyTolOverride(std::map<std::string, Tolerance>& t, const std::string& arg) {
  const auto eq = arg.find('=');
  std::string key = eq == std::string::npos ? arg : arg.substr(0, eq);
  std::string field = "default", which = key;
  if (const auto dot = key.rfind('.'); dot != std::string::npos) {
    field = key.substr(0, dot);
    which = key.substr(dot + 1);
  }
  std::vector<std::string> fields = ObservableComparison::fieldNames();
  fields.push_back("default");
  if (std::find(fields.begin(), fields.end(), field) == fields.end()) {
    throw InputError("--tol", "", unknownNameMessage("--tol: unknown field", field, "", fields, "fields"));
  }
  if (eq == std::string::npos || (which != "rtol" && which != "atol")) {
    throw InputError("--tol", "",
                     "expected FIELD.rtol=VALUE, FIELD.atol=VALUE, rtol=VALUE or atol=VALUE, not '" + arg + "'");
  }
  double v = 0;
  try {
    std::size_t used = 0;
    v = std::stod(arg.substr(eq + 1), &used);
    if (used != arg.size() - eq - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw InputError("--tol", "", "'" + arg.substr(eq + 1) + "' in '" + arg + "' is not a number");
  }
  if (!(v >= 0)) throw InputError("--tol", "", "a tolerance must be >= 0, not " + arg.substr(eq + 1));
  auto apply = [&](Tolerance& tol) { (which == "rtol" ? tol.rtol : tol.atol) = v; };
  if (field == "default") {
    for (auto& [k, tol] : t) {
      // rtol=X for every field, but a count stays exact.
      if (k == "contacts" && which == "rtol") continue;
      apply(tol);
    }
  } else {
    apply(t[field]);
  }
}

/// Reads the tolerances of a reference file, reporting every problem with its pointer.
std::map<std::string, Tolerance> readTolerances(const json& ref, const std::string& file) {
  std::map<std::string, Tolerance> t;
  if (!ref.contains("tolerances")) return t;
  std::vector<Problem> problems;
  const json& j = ref["tolerances"];
  if (!j.is_object()) throw InputError(file, "/tolerances", "expected an object {field: {rtol, atol}}");
  std::vector<std::string> fields = ObservableComparison::fieldNames();
  fields.push_back("default");
  for (const auto& [k, v] : j.items()) {
    const std::string ptr = "/tolerances/" + pointerEscape(k);
    if (std::find(fields.begin(), fields.end(), k) == fields.end()) {
      problems.push_back({file, ptr, unknownNameMessage("unknown field", k, "", fields, "fields")});
      continue;
    }
    if (!v.is_object()) {
      problems.push_back({file, ptr, "expected an object {\"rtol\": number, \"atol\": number}"});
      continue;
    }
    Tolerance tol;
    for (const auto& [kk, x] : v.items()) {
      if (kk != "rtol" && kk != "atol") {
        problems.push_back(
            {file, ptr + "/" + pointerEscape(kk), unknownNameMessage("unknown key", kk, "", {"rtol", "atol"}, "keys")});
      } else if (!x.is_number() || x.get<double>() < 0) {
        problems.push_back({file, ptr + "/" + kk, "expected a number >= 0, not " + x.dump()});
      } else {
        (kk == "rtol" ? tol.rtol : tol.atol) = x.get<double>();
      }
    }
    t[k] = tol;
  }
  if (!problems.empty()) throw InputError(problems);
  return t;
}

void checkReference(const json& ref, const std::string& file) {
  std::vector<Problem> p;
  if (!ref.is_object()) throw InputError(file, "", "a reference is a JSON object (made by sudodem-compare --update)");
  if (!ref.contains("sudodem-reference")) {
    p.push_back({file, "/sudodem-reference", "missing: this is not a reference made by sudodem-compare --update"});
  } else if (ref["sudodem-reference"] != 1) {
    p.push_back({file, "/sudodem-reference",
                 "expected 1 (the reference format version), not " + ref["sudodem-reference"].dump()});
  }
  if (!ref.contains("observables") || !ref["observables"].is_object() || !ref["observables"].contains("samples") ||
      !ref["observables"]["samples"].is_array()) {
    p.push_back({file, "/observables/samples", "missing or not an array: regenerate with sudodem-compare --update"});
  }
  if (ref.contains("steps") && !ref["steps"].is_null() && !ref["steps"].is_number_integer()) {
    p.push_back({file, "/steps", "expected an integer or null, not " + ref["steps"].dump()});
  }
  if (!p.empty()) throw InputError(p);
}

std::string userName() {
  if (const char* u = std::getenv("USER"); u && *u) return u;
  if (const passwd* pw = ::getpwuid(::getuid())) return pw->pw_name;
  return "unknown";
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return buf;
}

int report(const ObservableComparison::Report& r, const std::string& what) {
  std::fputs(ObservableComparison::format(r).c_str(), stdout);
  if (r.pass()) {
    std::printf("\nsudodem-compare: %s: no difference beyond tolerance\n", what.c_str());
    return 0;
  }
  std::printf("\nsudodem-compare: %s: %zu field%s beyond tolerance%s\n", what.c_str(), r.failedFields(),
              r.failedFields() == 1 ? "" : "s", r.structural.empty() ? "" : ", and structural differences");
  return kExitDifferent;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "sudodem-compare: compare a scene's observables (per-body forces, torques, positions, orientations, "
      "velocities, contact count, kinetic energy, contact stress) with a regression reference, or between two "
      "plugin directories"};
  std::string reference, update, dirA, dirB, runExe, keep;
  Options o;
  std::vector<std::string> tolArgs, pluginPaths;
  double rtol = 1e-9, atolScale = 1e-9;
  app.add_option("--scene", o.scene, "scene file (JSON)")->required();
  auto* refOpt = app.add_option("--reference", reference, "compare the run with this reference file");
  auto* updOpt = app.add_option("--update", update,
                                "(re)generate this reference file from a run, on purpose; it records who made it");
  auto* aOpt = app.add_option("--a", dirA, "plugin directory of run A (searched before the default plugins)");
  auto* bOpt = app.add_option("--b", dirB, "plugin directory of run B");
  aOpt->needs(bOpt);
  bOpt->needs(aOpt);
  refOpt->excludes(updOpt)->excludes(aOpt);
  updOpt->excludes(aOpt);
  app.add_option("--steps", o.steps, "run this many steps (default: the reference's, else the scene's)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--observe-every", o.every, "sample every this many steps (default 1; the last step always)")
      ->check(CLI::PositiveNumber);
  app.add_option("--tol", tolArgs,
                 "tolerance override: FIELD.rtol=X, FIELD.atol=X, or rtol=X / atol=X for all fields (repeatable); "
                 "|a-b| <= atol + rtol |ref|")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  app.add_option("--rtol", rtol, "with --update or --a/--b: the relative tolerance of every field (default 1e-9)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--atol-scale", atolScale,
                 "with --update or --a/--b: atol of a field = this times its largest magnitude (default 1e-9)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--plugin-path", pluginPaths, "plugin directory for --reference/--update runs (repeatable)")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  app.add_option("--set", o.sets, "override a scene value in every run: /json/pointer=value (repeatable)")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  app.add_option("--run", runExe, "the sudodem-run to use (default: the one next to sudodem-compare)");
  app.add_option("--keep", keep, "keep the runs' outputs and observables in this directory");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitInput;
  }
  // The command as a reader would type it: no build directory of the machine that wrote it.
  std::string command = "sudodem-compare";
  for (int i = 1; i < argc; ++i) command += " " + std::string(argv[i]);

  fs::path work;
  auto cleanup = [&] {
    if (keep.empty() && !work.empty()) {
      std::error_code ec;
      fs::remove_all(work, ec);
    }
  };
  try {
    if (refOpt->count() + updOpt->count() + aOpt->count() == 0) {
      throw InputError("", "", "say what to compare: --reference REF.json, --update REF.json or --a DIR --b DIR");
    }
    {
      std::error_code ec;
      if (!fs::is_regular_file(o.scene, ec)) throw InputError(o.scene, "", "the scene file does not exist");
    }
    {
      // Bad overrides are reported before any run.
      auto probe = ObservableComparison::defaultTolerances(json::object());
      for (const auto& t : tolArgs) applyTolOverride(probe, t);
    }
    o.runExe = runExe.empty() ? defaultRunExecutable() : fs::path(runExe);
    if (::access(o.runExe.c_str(), X_OK) != 0) {
      throw InputError("--run", "", "'" + o.runExe.string() + "' is not an executable sudodem-run");
    }
    for (const auto& d : {dirA, dirB}) {
      if (!d.empty() && !fs::is_directory(d)) throw InputError("--a/--b", "", "'" + d + "' is not a directory");
    }
    for (const auto& d : pluginPaths) {
      if (!fs::is_directory(d)) throw InputError("--plugin-path", "", "'" + d + "' is not a directory");
    }
    if (keep.empty()) {
      std::string tmpl = (fs::temp_directory_path() / "sudodem-compare-XXXXXX").string();
      if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("cannot create a temporary directory");
      work = tmpl;
    } else {
      work = keep;
      fs::create_directories(work);
    }
    o.work = work;

    int rc = 0;
    if (aOpt->count() > 0) {
      const json a = observe(o, {"A", {dirA}});
      const json b = observe(o, {"B", {dirB}});
      std::printf("scene %s, %lld steps\n\n", o.scene.c_str(), a.value("steps", -1LL));
      printManifests("A: " + dirA, a["provenance"], "B: " + dirB, b["provenance"]);
      auto tol = ObservableComparison::defaultTolerances(a, rtol, atolScale);
      for (const auto& t : tolArgs) applyTolOverride(tol, t);
      const ObservableComparison cmp(tol);
      rc = report(cmp.compare(a, b), "A vs B (A is the reference)");
    } else if (updOpt->count() > 0) {
      json old;
      std::error_code ec;
      if (fs::exists(update, ec)) {
        try {
          old = json::parse(slurp(update));
        } catch (const json::exception&) {
          old = json();
        }
      }
      const json run = observe(o, {"run", pluginPaths});
      auto tol = ObservableComparison::defaultTolerances(run, rtol, atolScale);
      // Tolerances edited by hand in an existing reference survive its regeneration.
      if (old.is_object() && old.contains("tolerances") && old["tolerances"].is_object()) {
        for (const auto& [k, v] : readTolerances(old, update)) tol[k] = v;
      }
      for (const auto& t : tolArgs) applyTolOverride(tol, t);
      json prov = run["provenance"];
      // Plugins by file name: the reference is committed, the build directory is not.
      if (prov.contains("plugins") && prov["plugins"].is_array()) {
        for (auto& pl : prov["plugins"]) {
          if (pl.contains("file") && pl["file"].is_string())
            pl["file"] = std::filesystem::path(pl["file"].get<std::string>()).filename().string();
        }
      }
      json ref = {{"sudodem-reference", 1},
                  {"label",
                   "REGRESSION REFERENCE: the recorded output of an earlier run of this code, not ground truth. It "
                   "detects changes; whether a change is right is for the physics tests and the reviewer to say. "
                   "Regenerate on purpose with: sudodem-compare --update <this file> --scene <scene>"},
                  {"generated",
                   {{"user", userName()},
                    {"host", prov.value("host", "")},
                    {"date", utcNow()},
                    {"command", command},
                    {"kernel", prov.value("kernel", json::object())},
                    {"plugins", prov.value("plugins", json::array())},
                    {"dispatch", prov.value("dispatch", json::array())}}},
                  {"scene", o.scene},
                  {"steps", o.steps >= 0 ? json(o.steps) : json(nullptr)},
                  {"observeEvery", o.every},
                  {"components", run.value("components", json::array())},
                  {"tolerances", ObservableComparison::toJson(tol)},
                  {"observables", {{"fields", run["fields"]}, {"samples", run["samples"]}}}};
      writeFileAtomically(update, ref.dump(1) + "\n");
      std::printf("sudodem-compare: wrote the regression reference %s (%zu samples, %lld steps of %s)\n",
                  update.c_str(), run["samples"].size(), run.value("steps", -1LL), o.scene.c_str());
    } else {
      const json ref = readJson(reference, "the reference");
      checkReference(ref, reference);
      auto tol = ObservableComparison::defaultTolerances(ref["observables"], 1e-9, 1e-9);
      for (const auto& [k, v] : readTolerances(ref, reference)) tol[k] = v;
      for (const auto& t : tolArgs) applyTolOverride(tol, t);
      if (o.steps < 0 && ref.contains("steps") && ref["steps"].is_number_integer()) {
        o.steps = ref["steps"].get<long long>();
      }
      if (ref.contains("observeEvery") && ref["observeEvery"].is_number_integer()) {
        o.every = ref["observeEvery"].get<long long>();
      }
      const json run = observe(o, {"run", pluginPaths});
      const json& gen = ref.contains("generated") ? ref["generated"] : json::object();
      std::printf("scene %s, %lld steps; reference %s made by %s on %s, %s\n\n", o.scene.c_str(),
                  run.value("steps", -1LL), reference.c_str(), gen.value("user", "?").c_str(),
                  gen.value("host", "?").c_str(), gen.value("date", "?").c_str());
      printManifests("reference", gen, "this run", run["provenance"]);
      const ObservableComparison cmp(tol);
      rc = report(cmp.compare(ref["observables"], run), "run vs reference");
    }
    cleanup();
    return rc;
  } catch (const std::exception& e) {
    cleanup();
    return reportFatal(e);
  }
}

// SPDX-License-Identifier: GPL-3.0-or-later
// sudodem-compare: run a scene and compare its observables with a regression reference,
// or run it with two plugin directories and compare the two runs.

#include <fcntl.h>
#include <pwd.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sudodem/kernel/AtomicFile.hpp"
#include "sudodem/kernel/Diagnostics.hpp"
#include "sudodem/kernel/JsonReader.hpp"

#include "ObservableComparison.hpp"
#include "ObservableReader.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace sudodem;

namespace {

constexpr int kExitDifferent = 1;
constexpr int kExitInput = 2;
/// Sampling interval of --a/--b and of new references: a long run is compared at a few
/// hundred points, not at every step (what --observe-every 1 does).
constexpr long long kDefaultEvery = 100;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The text of a JSON input of sudodem-compare (a reference, possibly edited by hand or
/// not what it claims to be): a regular file of at most the size of a scene file, read in
/// chunks so that a file growing meanwhile cannot take all memory.
std::string readJsonText(const std::string& file, const std::string& what) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec || !fs::exists(st)) throw InputError(file, "", what + " does not exist");
  if (!fs::is_regular_file(st)) throw InputError(file, "", what + " is not a regular file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "", "cannot read " + what);
  std::string text = JsonReader::readAtMost(in, JsonReader::kMaxFileBytes);
  if (text.size() > JsonReader::kMaxFileBytes) {
    throw InputError(file, "",
                     what + " has more than " + std::to_string(JsonReader::kMaxFileBytes >> 20) +
                         " MiB; a reference holds a short run (sample it with --observe-every)");
  }
  if (in.bad()) throw InputError(file, "", "cannot read " + what + " (read error)");
  return text;
}

/// Parsed within the limits of a scene file (nesting depth, numbers of a double): a hostile
/// reference is bad input with its line and column, never a crash.
json readJson(const std::string& file, const std::string& what) {
  return JsonReader::parse(readJsonText(file, what), file);
}

/// The sudodem-run next to this executable (staged build/bin or installed bin).
fs::path defaultRunExecutable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) return self.parent_path() / "sudodem-run";
  return "sudodem-run";
}

struct RunSpec {
  std::string name;  ///< "A", "B", "run"
  std::vector<std::string> pluginPaths;
};

struct Options {
  fs::path runExe;
  std::string scene;
  long long steps = -1;
  long long every = kDefaultEvery;
  std::vector<std::string> sets;
  fs::path work;
  bool keep = false;
};

/// The last lines of a log, for a failure message that shows why without flooding.
std::string tail(const std::string& text, std::size_t lines) {
  std::size_t pos = text.size();
  if (pos > 0 && text[pos - 1] == '\n') --pos;
  for (std::size_t n = 0; n < lines; ++n) {
    if (pos == 0) return text;
    const std::size_t nl = text.rfind('\n', pos - 1);
    if (nl == std::string::npos) return text;
    pos = nl;
  }
  return text.substr(pos + 1);
}

/// A sudodem-run in a child process, so that two builds of one plugin (same file name)
/// never share an address space. It sends its observables sample by sample through a
/// pipe; the parent reads them as they come and holds one sample per run. A Run that is
/// destroyed before its child ended kills it: no comparison leaves a run behind.
class Run {
 public:
  Run(const Options& o, RunSpec spec) : o_(o), spec_(std::move(spec)) {
    const fs::path dir = o.work / spec_.name;
    fs::create_directories(dir);
    log_ = dir / "sudodem-run.log";
    std::vector<std::string> args = {o.runExe.string(),
                                     o.scene,
                                     "-q",
                                     "--threads",
                                     "1",
                                     "--out",
                                     (dir / "out").string(),
                                     "--observables-fd",
                                     std::to_string(kChildFd),
                                     "--observe-every",
                                     std::to_string(o.every)};
    // What --keep keeps: the whole observables document of each run, too.
    if (o.keep) args.insert(args.end(), {"--dump-observables", (dir / "observables.json").string()});
    for (const auto& p : spec_.pluginPaths) args.insert(args.end(), {"--plugin-path", p});
    if (o.steps >= 0) args.insert(args.end(), {"--iterations", std::to_string(o.steps)});
    for (const auto& s : o.sets) args.insert(args.end(), {"--set", s});
    int fds[2];
    // Close-on-exec: the other run's child must not hold this pipe open (it would never end).
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("cannot create a pipe: ") + strerror(errno));
    std::fflush(nullptr);
    pid_ = ::fork();
    if (pid_ < 0) {
      ::close(fds[0]);
      ::close(fds[1]);
      throw std::runtime_error("cannot start " + o.runExe.string());
    }
    if (pid_ == 0) {
      const int logFd = ::open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (logFd >= 0) {
        ::dup2(logFd, STDOUT_FILENO);
        ::dup2(logFd, STDERR_FILENO);
        ::close(logFd);
      }
      if (fds[1] == kChildFd) {
        ::fcntl(kChildFd, F_SETFD, 0);
      } else {
        ::dup2(fds[1], kChildFd);
      }
      std::vector<char*> cargv;
      for (auto& a : args) cargv.push_back(a.data());
      cargv.push_back(nullptr);
      ::execv(cargv[0], cargv.data());
      std::fprintf(stderr, "cannot run %s: %s\n", cargv[0], strerror(errno));
      ::_exit(127);
    }
    ::close(fds[1]);
    fd_ = fds[0];
    reader_ = std::make_unique<ObservableReader>(fd_);
  }
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;

  ~Run() {
    if (fd_ >= 0) ::close(fd_);
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      wait();
    }
  }

  const std::string& name() const { return spec_.name; }
  const json& header() const { return header_; }
  long long steps() const { return steps_; }
  const ObservableSample& sample() const { return reader_->sample(); }

  /// Reads up to the header; a run that stops before is reported.
  void start() {
    const auto r = reader_->next();
    if (r != ObservableReader::Record::Header) stopped(r);
    header_ = reader_->document();
  }

  /// Advances to the next sample; false after the last one (the run has ended well).
  bool next() {
    const auto r = reader_->next();
    if (r == ObservableReader::Record::Sample) return true;
    if (r != ObservableReader::Record::End) stopped(r);
    steps_ = reader_->document().value("steps", -1LL);
    const int rc = wait();
    if (rc != 0) failed(rc, "ended with status " + std::to_string(rc) + " after sending all its samples");
    return false;
  }

  /// Set when a failed run's log is kept for the user.
  static inline bool keepWork = false;

 private:
  static constexpr int kChildFd = 3;

  int wait() {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0) {
      if (errno != EINTR) {
        status = 0;
        break;
      }
    }
    reaped_ = true;
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    signal_ = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    return 128 + signal_;
  }

  /// The stream ended before the run's end record: the child failed or died.
  [[noreturn]] void stopped(ObservableReader::Record r) {
    if (fd_ >= 0) {
      ::close(fd_);
      fd_ = -1;
    }
    // A child that sends garbage is not waited for.
    if (r == ObservableReader::Record::Broken) ::kill(pid_, SIGKILL);
    const int rc = wait();
    std::string why;
    if (signal_ != 0) {
      why = std::string("was killed by signal ") + std::to_string(signal_) + " (" + strsignal(signal_) + ")";
    } else {
      why = "exited with status " + std::to_string(rc);
    }
    if (r == ObservableReader::Record::Broken) why += "; its observables stream was broken: " + reader_->error();
    failed(rc, why);
  }

  [[noreturn]] void failed(int rc, const std::string& why) {
    const std::string text = slurp(log_);
    const std::string which = spec_.name == "run" ? "the run" : "run " + spec_.name;
    if (rc == kExitInput) {
      // sudodem-run has already named the file, the JSON pointer and the nearest names.
      std::fputs(text.c_str(), stderr);
      throw InputError(o_.scene, "",
                       "sudodem-run refused the input" +
                           (spec_.name == "run" ? std::string() : " of run " + spec_.name) + " (messages above)");
    }
    keepWork = true;
    std::fprintf(stderr, "--- last lines of %s ---\n%s--- end of %s ---\n", log_.c_str(), tail(text, 20).c_str(),
                 log_.c_str());
    throw std::runtime_error(which + " (" + o_.runExe.string() + ") " + why + "; its log: " + log_.string());
  }

  const Options& o_;
  RunSpec spec_;
  fs::path log_;
  pid_t pid_ = -1;
  int fd_ = -1;
  bool reaped_ = false;
  int signal_ = 0;
  std::unique_ptr<ObservableReader> reader_;
  json header_;
  long long steps_ = -1;
};

/// Walks two step-ordered sample sequences together: equal steps are compared, a step of
/// one side only is a structural difference.
template <class NextA, class NextB, class SampleA, class SampleB>
void compareStreams(ObservableComparison& cmp, NextA nextA, SampleA sampleA, NextB nextB, SampleB sampleB) {
  bool ha = nextA(), hb = nextB();
  while (ha || hb) {
    if (ha && hb && sampleA().step == sampleB().step) {
      cmp.add(sampleA(), sampleB());
      ha = nextA();
      hb = nextB();
    } else if (hb && (!ha || sampleB().step < sampleA().step)) {
      cmp.onlyInTest(sampleB().step);
      hb = nextB();
    } else {
      cmp.onlyInReference(sampleA().step);
      ha = nextA();
    }
  }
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
  auto apply = [&](Tolerance& tol) {
    if (which == "rtol") {
      tol.rtol = v;
    } else {
      // An atol given is the atol, not added to the one scaled with the field.
      tol.atol = v;
      tol.atolScale = 0;
    }
  };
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

double peakMegabytes(int who) {
  rusage u{};
  ::getrusage(who, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // kB on Linux
}

int report(const ObservableComparison::Report& r, const std::string& what, long long every) {
  std::fputs(ObservableComparison::format(r).c_str(), stdout);
  // What the streaming costs, visible to the user (and checked by tests/compare).
  std::printf(
      "\n%zu samples compared (every %lld steps and the last); peak memory: sudodem-compare %.1f MB, "
      "largest run %.1f MB\n",
      r.samples, every, peakMegabytes(RUSAGE_SELF), peakMegabytes(RUSAGE_CHILDREN));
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
  auto* everyOpt = app.add_option("--observe-every", o.every,
                                  "compare every this many steps (default 100; the last step always; --reference: "
                                  "the reference's; --update: the regenerated reference's, else 100)")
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
    if (Run::keepWork && keep.empty() && !work.empty()) {
      std::fprintf(stderr, "sudodem-compare: kept the runs' outputs and logs in %s\n", work.c_str());
    }
    if (keep.empty() && !work.empty() && !Run::keepWork) {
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
      auto probe = ObservableComparison::defaultTolerances();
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
    o.keep = !keep.empty();

    int rc = 0;
    if (aOpt->count() > 0) {
      // Both runs advance together: the parent holds one sample of each.
      Run a(o, {"A", {dirA}}), b(o, {"B", {dirB}});
      a.start();
      b.start();
      auto tol = ObservableComparison::defaultTolerances(rtol, atolScale);
      for (const auto& t : tolArgs) applyTolOverride(tol, t);
      ObservableComparison cmp(tol);
      compareStreams(
          cmp, [&] { return a.next(); }, [&]() -> const ObservableSample& { return a.sample(); },
          [&] { return b.next(); }, [&]() -> const ObservableSample& { return b.sample(); });
      std::printf("scene %s, %lld steps\n\n", o.scene.c_str(), a.steps());
      printManifests("A: " + dirA, a.header().value("provenance", json::object()), "B: " + dirB,
                     b.header().value("provenance", json::object()));
      rc = report(cmp.report(), "A vs B (A is the reference)", o.every);
    } else if (updOpt->count() > 0) {
      json old;
      std::error_code ec;
      if (fs::exists(update, ec)) {
        // Not JSON at all: overwritten as before; beyond the limits or not a file: bad input.
        old = JsonReader::parseIfJson(readJsonText(update, "the reference to update"), update).value_or(json());
      }
      // A regenerated reference keeps its sampling, as it keeps hand-edited tolerances.
      if (everyOpt->count() == 0 && old.is_object() && old.contains("observeEvery") &&
          old["observeEvery"].is_number_integer() && old["observeEvery"].get<long long>() > 0) {
        o.every = old["observeEvery"].get<long long>();
      }
      auto tol = ObservableComparison::defaultTolerances(rtol, atolScale);
      // Tolerances edited by hand in an existing reference survive its regeneration.
      if (old.is_object() && old.contains("tolerances") && old["tolerances"].is_object()) {
        for (const auto& [k, v] : readTolerances(old, update)) tol[k] = v;
      }
      for (const auto& t : tolArgs) applyTolOverride(tol, t);
      // A reference holds every sample of its run (regression scenes are short); only the
      // scales of the tolerances are summarised on the way.
      Run run(o, {"run", pluginPaths});
      run.start();
      ObservableComparison scales(tol);
      json samples = json::array();
      while (run.next()) {
        scales.addScale(run.sample());
        samples.push_back(run.sample().toJson());
      }
      for (const auto& [k, v] : scales.report().tolerances) tol[k] = v;
      const json& header = run.header();
      json prov = header.value("provenance", json::object());
      // Plugins by file name: the reference is committed, the build directory is not.
      if (prov.contains("plugins") && prov["plugins"].is_array()) {
        for (auto& pl : prov["plugins"]) {
          if (pl.contains("file") && pl["file"].is_string())
            pl["file"] = std::filesystem::path(pl["file"].get<std::string>()).filename().string();
        }
      }
      const std::size_t count = samples.size();
      json ref = {
          {"sudodem-reference", 1},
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
          {"components", header.value("components", json::array())},
          {"tolerances", ObservableComparison::toJson(tol)},
          {"observables", {{"fields", header.value("fields", json::object())}, {"samples", std::move(samples)}}}};
      writeFileAtomically(update, ref.dump(1) + "\n");
      std::printf("sudodem-compare: wrote the regression reference %s (%zu samples, %lld steps of %s)\n",
                  update.c_str(), count, run.steps(), o.scene.c_str());
    } else {
      // A reference is small (it holds every sample of a short run): read whole, converted
      // one sample at a time as the run's arrive.
      const json ref = readJson(reference, "the reference");
      checkReference(ref, reference);
      auto tol = ObservableComparison::defaultTolerances(1e-9, 1e-9);
      for (const auto& [k, v] : readTolerances(ref, reference)) tol[k] = v;
      for (const auto& t : tolArgs) applyTolOverride(tol, t);
      if (o.steps < 0 && ref.contains("steps") && ref["steps"].is_number_integer()) {
        o.steps = ref["steps"].get<long long>();
      }
      if (ref.contains("observeEvery") && ref["observeEvery"].is_number_integer() &&
          ref["observeEvery"].get<long long>() > 0) {
        o.every = ref["observeEvery"].get<long long>();
      }
      const json& refSamples = ref["observables"]["samples"];
      // Validated before the run: a malformed reference is bad input, named with its pointer.
      std::vector<std::pair<long long, std::size_t>> order;
      for (std::size_t i = 0; i < refSamples.size(); ++i) {
        const auto s =
            ObservableSample::fromJson(refSamples[i], reference, "/observables/samples/" + std::to_string(i));
        order.emplace_back(s.step, i);
      }
      std::stable_sort(order.begin(), order.end());
      Run run(o, {"run", pluginPaths});
      run.start();
      ObservableComparison cmp(tol);
      std::size_t at = 0;
      ObservableSample refSample;
      compareStreams(
          cmp,
          [&] {
            if (at >= order.size()) return false;
            const std::size_t i = order[at++].second;
            refSample =
                ObservableSample::fromJson(refSamples[i], reference, "/observables/samples/" + std::to_string(i));
            return true;
          },
          [&]() -> const ObservableSample& { return refSample; }, [&] { return run.next(); },
          [&]() -> const ObservableSample& { return run.sample(); });
      const json& gen = ref.contains("generated") ? ref["generated"] : json::object();
      std::printf("scene %s, %lld steps; reference %s made by %s on %s, %s\n\n", o.scene.c_str(), run.steps(),
                  reference.c_str(), gen.value("user", "?").c_str(), gen.value("host", "?").c_str(),
                  gen.value("date", "?").c_str());
      printManifests("reference", gen, "this run", run.header().value("provenance", json::object()));
      rc = report(cmp.report(), "run vs reference", o.every);
    }
    cleanup();
    return rc;
  } catch (const std::exception& e) {
    cleanup();
    return reportFatal(e);
  }
}

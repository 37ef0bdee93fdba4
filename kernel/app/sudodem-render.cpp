// SPDX-License-Identifier: GPL-3.0-or-later
// sudodem-render: a picture of a state (checkpoint, --dump-final file with its scene, or a
// VTK step of the output-vtk plugin) through POV-Ray.

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "sudodem/Suggest.hpp"
#include "sudodem/kernel/CheckpointFile.hpp"
#include "sudodem/kernel/Diagnostics.hpp"
#include "sudodem/kernel/Kernel.hpp"
#include "sudodem/kernel/SceneLoader.hpp"

#include "PovScene.hpp"
#include "RenderState.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace sudodem;

namespace {

constexpr int kExitInput = 2;

enum class Format { Checkpoint, Dump, Vtk };

/// What a state file is, from its first bytes (a checkpoint's magic, a VTK XML header, or
/// lines of numbers) rather than its name alone.
Format detect(const std::string& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(file, "", "no such file");
  if (!fs::is_regular_file(file, ec)) throw InputError(file, "", "not a regular file");
  std::ifstream in(file, std::ios::binary);
  std::string head(512, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.rfind("SDCK", 0) == 0 || fs::path(file).extension() == ".sdck") return Format::Checkpoint;
  if (head.find("<VTKFile") != std::string::npos) return Format::Vtk;
  static const std::regex dumpLine(R"(^\s*\d+(\s+[-+0-9.eEinfa]+){13}\s*$)");
  const std::string first = head.substr(0, head.find('\n'));
  if (head.find('\n') != std::string::npos && std::regex_match(first, dumpLine)) return Format::Dump;
  throw InputError(file, "",
                   "unknown state format: expected a checkpoint (.sdck, sudodem-run --checkpoint-final), a "
                   "--dump-final file (with --scene) or a VTK step of the output-vtk plugin "
                   "(<base>-surfaces-<step>.vtu)");
}

/// Loads the plugins a scene names (all when it names none), as sudodem-run does.
void loadPluginsFor(Kernel& kernel, const json& doc, const std::vector<std::string>& pluginPaths) {
  std::vector<fs::path> dirs(pluginPaths.begin(), pluginPaths.end());
  for (const auto& d : dirs) {
    if (!fs::is_directory(d)) throw InputError("--plugin-path", "", "'" + d.string() + "' is not a directory");
  }
  std::set<std::string> only;
  if (doc.is_object() && doc.contains("plugins") && doc["plugins"].is_array()) {
    for (const auto& p : doc["plugins"])
      if (p.is_string()) only.insert(p.get<std::string>());
  }
  kernel.loadPlugins(Kernel::pluginSearchPath(dirs), only);
}

RenderState loadState(const std::string& file, const std::string& sceneFile, const std::vector<std::string>& paths,
                      int resolution) {
  const Format format = detect(file);
  if (format == Format::Vtk) {
    if (!sceneFile.empty()) spdlog::warn("--scene is not used: a VTK step holds the shapes");
    return RenderState::fromVtk(file);
  }
  Kernel kernel;
  if (format == Format::Checkpoint) {
    if (!sceneFile.empty()) spdlog::warn("--scene is not used: a checkpoint holds its scene");
    json ckpt = CheckpointFile::read(file);
    loadPluginsFor(kernel, ckpt["scene"], paths);
    auto sim = kernel.resume(ckpt, file);
    return RenderState::fromScene(sim->scene, resolution);
  }
  if (sceneFile.empty()) {
    throw InputError(file, "",
                     "a --dump-final file holds positions and orientations only: give the scene it was run from "
                     "with --scene SCENE.json (or render a checkpoint, which holds its scene)");
  }
  if (!fs::exists(sceneFile)) throw InputError(sceneFile, "", "no such file (--scene)");
  json doc;
  std::ifstream sceneIn(sceneFile, std::ios::binary);
  std::string magic(4, '\0');
  sceneIn.read(magic.data(), 4);
  if (magic == "SDCK" || fs::path(sceneFile).extension() == ".sdck") {
    json ckpt = CheckpointFile::read(sceneFile);
    loadPluginsFor(kernel, ckpt["scene"], paths);
    auto sim = kernel.resume(ckpt, sceneFile);
    RenderState st = RenderState::fromScene(sim->scene, resolution);
    st.applyDump(file);
    return st;
  }
  doc = SceneLoader::readFile(sceneFile);
  loadPluginsFor(kernel, doc, paths);
  auto sim = kernel.loadScene(doc, sceneFile);
  RenderState st = RenderState::fromScene(sim->scene, resolution);
  st.applyDump(file);
  return st;
}

void parseView(const std::string& view, bool flat, PovScene::Options& o) {
  const std::map<std::string, std::pair<double, double>> named = {
      {"iso", {-50, 28}}, {"top", {-90, 90}}, {"bottom", {-90, -90}}, {"front", {-90, 0}},
      {"back", {90, 0}},  {"side", {0, 0}},   {"right", {0, 0}},      {"left", {180, 0}}};
  if (view.empty()) {
    // A 2D scene lies in the x-y plane: seen from above.
    const auto& v = named.at(flat ? "top" : "iso");
    o.azimuth = v.first, o.elevation = v.second;
    return;
  }
  if (auto it = named.find(view); it != named.end()) {
    o.azimuth = it->second.first, o.elevation = it->second.second;
    return;
  }
  double az = 0, el = 0;
  char comma = 0;
  std::istringstream in(view);
  if (in >> az >> comma >> el && comma == ',' && in.peek() == EOF && std::abs(el) <= 90) {
    o.azimuth = az, o.elevation = el;
    return;
  }
  std::vector<std::string> names;
  for (const auto& [n, v] : named) names.push_back(n);
  names.push_back("AZIMUTH,ELEVATION (degrees, elevation in [-90, 90])");
  throw InputError("--view", "", unknownNameMessage("unknown view", view, "", names, "views"));
}

void parseSize(const std::string& size, PovScene::Options& o) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(size);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || in.peek() != EOF || w < 16 || h < 16 || w > 10000 ||
      h > 10000) {
    throw InputError("--size", "",
                     "expects WIDTHxHEIGHT in pixels (16 .. 10000 each), e.g. 800x600, not '" + size + "'");
  }
  o.width = w, o.height = h;
}

/// Runs povray in `dir` (its file-access rules allow the current directory), its output
/// in dir/povray.log. Returns the exit status (127: could not start).
int runPovray(const std::string& povray, const fs::path& dir, const PovScene::Options& o, bool antialias) {
  std::vector<std::string> args = {povray,
                                   "+Iscene.pov",
                                   "+Orender.png",
                                   "+FN",
                                   "+W" + std::to_string(o.width),
                                   "+H" + std::to_string(o.height),
                                   "-D",
                                   "-P",
                                   "-V",
                                   "+Q9",
                                   "-UA"};
  if (antialias) args.insert(args.end(), {"+A0.1", "+AM2", "+R2"});
  const pid_t pid = ::fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) std::_Exit(127);
    std::FILE* log = std::freopen("povray.log", "w", stdout);
    if (log == nullptr || ::dup2(STDOUT_FILENO, STDERR_FILENO) < 0) std::_Exit(127);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execvp(argv[0], argv.data());
    std::_Exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0) return 127;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

std::string tail(const fs::path& file, std::size_t lines) {
  std::ifstream in(file);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) all.push_back(l);
  std::string out;
  for (std::size_t k = all.size() > lines ? all.size() - lines : 0; k < all.size(); ++k) out += "  " + all[k] + "\n";
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sudodem-render: a picture of a SudoDEM-NG state through POV-Ray"};
  std::string stateArg, pngArg, sceneArg, sizeArg = "800x600", viewArg, colorArg = "material", rangeArg, povray;
  std::vector<std::string> pluginPaths;
  bool ortho = false, keepPov = false, noLegend = false, noAntialias = false;
  int resolution = 8;
  app.add_option("state", stateArg,
                 "a checkpoint (.sdck), a --dump-final file (with --scene) or a VTK step of the output-vtk plugin "
                 "(<base>-surfaces-<step>.vtu)")
      ->required();
  app.add_option("--png", pngArg, "the picture to write (PNG)")->required();
  app.add_option("--scene", sceneArg, "the scene (JSON, or a checkpoint) a --dump-final file was run from");
  app.add_option("--size", sizeArg, "picture size WIDTHxHEIGHT in pixels (default 800x600)");
  app.add_option("--view", viewArg,
                 "view direction: iso (default; top for a 2D state), top, bottom, front, back, side (= right), left, "
                 "or AZIMUTH,ELEVATION in degrees (azimuth from +x towards +y)");
  app.add_flag("--ortho", ortho, "orthographic (parallel) projection instead of perspective");
  app.add_option("--color,--colour", colorArg,
                 "colour by: material (default), or a per-body field: id, x, y, z, velocity, angVel, radius, "
                 "coordination (checkpoints), and the particles' arrays of a VTK step (force, torque, ...)");
  app.add_option("--range", rangeArg, "MIN,MAX of the colour bar (default: the field's range)");
  app.add_flag("--no-legend", noLegend, "no colour bar or material key");
  app.add_option("--resolution", resolution,
                 "tessellation of shapes drawn as meshes (icosahedron edges cut into this many parts; default 8)")
      ->check(CLI::Range(1, 40));
  app.add_flag("--keep-pov", keepPov, "also write the POV-Ray scene next to the picture (<png without .png>.pov)");
  app.add_flag("--no-antialias", noAntialias, "faster, jagged edges");
  app.add_option("--povray", povray, "the POV-Ray program (default: $SUDODEM_POVRAY, else povray on the PATH)");
  app.add_option("--plugin-path", pluginPaths, "directory searched first for plugins (repeatable)")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitInput;
  }
  auto logger = spdlog::stderr_color_mt("sudodem");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("%^%l%$: %v");
  // The resolved scene's compatibility notes were shown when it ran.
  spdlog::set_level(spdlog::level::err);

  fs::path tmp;
  try {
    PovScene::Options opt;
    parseSize(sizeArg, opt);
    opt.orthographic = ortho;
    opt.legend = !noLegend;
    if (!rangeArg.empty()) {
      double a = 0, b = 0;
      char comma = 0;
      std::istringstream in(rangeArg);
      if (!(in >> a >> comma >> b) || comma != ',' || in.peek() != EOF || !(a < b)) {
        throw InputError("--range", "", "expects MIN,MAX with MIN < MAX, not '" + rangeArg + "'");
      }
      opt.range = std::pair{a, b};
    }
    const fs::path png = pngArg;
    if (png.extension() != ".png")
      throw InputError("--png", "", "the picture's name must end in .png: '" + pngArg + "'");
    const fs::path pngDir = png.has_parent_path() ? png.parent_path() : fs::path(".");
    if (!fs::is_directory(pngDir)) {
      throw InputError("--png", "", "the directory '" + pngDir.string() + "' does not exist");
    }
    if (::access(pngDir.c_str(), W_OK) != 0) {
      throw InputError("--png", "", "the directory '" + pngDir.string() + "' is not writable");
    }

    parseView(viewArg, false, opt);  // a bad --view is reported before the state is loaded
    RenderState st = loadState(stateArg, sceneArg, pluginPaths, resolution);
    st.addGeometricFields();
    if (st.bodies.empty()) throw InputError(stateArg, "", "holds no particle to draw");
    opt.colorBy = colorArg;
    if (colorArg != "material" && st.fields.find(colorArg) == st.fields.end()) {
      std::vector<std::string> names = {"material"};
      for (const auto& [n, v] : st.fields)
        if (n != "material") names.push_back(n);
      throw InputError("--color", "", unknownNameMessage("unknown field", colorArg, " of this state", names, "fields"));
    }
    Vector3r lo, hi;
    st.bounds(lo, hi);
    const Real extent = (hi - lo).maxCoeff();
    const bool flat = (hi.z() - lo.z()) < 1e-3 * extent;
    parseView(viewArg, flat, opt);

    const std::string pov = PovScene(st, opt).str();
    tmp = fs::temp_directory_path() / ("sudodem-render-" + std::to_string(::getpid()));
    fs::create_directories(tmp);
    {
      std::ofstream out(tmp / "scene.pov");
      out << pov;
      if (!out) throw std::runtime_error("cannot write " + (tmp / "scene.pov").string());
    }
    if (keepPov) {
      fs::path kept = png;
      kept.replace_extension(".pov");
      fs::copy_file(tmp / "scene.pov", kept, fs::copy_options::overwrite_existing);
    }
    if (povray.empty()) {
      const char* env = std::getenv("SUDODEM_POVRAY");
      povray = env != nullptr && *env != '\0' ? env : "povray";
    }
    const int rc = runPovray(povray, tmp, opt, !noAntialias);
    if (rc != 0 || !fs::exists(tmp / "render.png")) {
      std::string why = rc == 127
                            ? "could not run '" + povray + "' (install the Debian package povray, or give --povray)"
                            : "'" + povray + "' failed (exit status " + std::to_string(rc) + ")";
      std::fprintf(stderr, "error: %s; the end of its output:\n%s", why.c_str(), tail(tmp / "povray.log", 12).c_str());
      if (!keepPov) std::fprintf(stderr, "(--keep-pov keeps the scene it was given)\n");
      fs::remove_all(tmp);
      return 1;
    }
    fs::copy_file(tmp / "render.png", png, fs::copy_options::overwrite_existing);
    fs::remove_all(tmp);
    std::printf("wrote %s (%dx%d, %zu bodies, %zu walls, coloured by %s)\n", pngArg.c_str(), opt.width, opt.height,
                st.bodies.size(), st.walls.size(), colorArg.c_str());
    return 0;
  } catch (const std::exception& e) {
    if (!tmp.empty()) {
      std::error_code ec;
      fs::remove_all(tmp, ec);
    }
    return reportFatal(e);
  }
}

// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/SceneLoader.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

#include "sudodem/Engine.hpp"
#include "sudodem/Generator.hpp"
#include "sudodem/Material.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/Shape.hpp"
#include "sudodem/kernel/CheckpointFile.hpp"
#include "sudodem/kernel/ComponentFactory.hpp"
#include "sudodem/kernel/Diagnostics.hpp"
#include "sudodem/kernel/Expression.hpp"
#include "sudodem/kernel/InteractionLoop.hpp"

namespace sudodem {

using nlohmann::json;
namespace fs = std::filesystem;

const std::vector<std::string>& SceneLoader::topLevelKeys() {
  static const std::vector<std::string> keys = {"sudodem", "description", "dimension", "seed",   "variables",
                                                "plugins", "dt",          "materials", "bodies", "engines",
                                                "run",     "stages",      "start"};
  return keys;
}

json SceneLoader::parse(const std::string& text, const std::string& fileName) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // Turn the byte offset into line and column, which is what an editor shows.
    std::size_t line = 1, col = 1;
    const std::size_t upto = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    for (std::size_t i = 0; i < upto; ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    std::string what = e.what();
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line 3, column 1: syntax error ..."
    const auto colon = what.find(": ", what.find("parse error"));
    const std::string detail = colon == std::string::npos ? what : what.substr(colon + 2);
    throw InputError(
        fileName + ":" + std::to_string(line) + ":" + std::to_string(col), "",
        "invalid JSON at line " + std::to_string(line) + ", column " + std::to_string(col) + ": " + detail);
  }
}

json SceneLoader::readFile(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(file.string(), "", "no such scene file");
  if (fs::is_directory(file, ec)) throw InputError(file.string(), "", "is a directory, not a scene file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "", "cannot read the scene file (permission denied?)");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), file.string());
}

namespace {

/// Builds bodies (directly listed or from generators) into the scene.
class BodyBuilder : public GeneratorContext {
 public:
  BodyBuilder(ComponentFactory& f, Scene& scene, const std::map<std::string, int>& materialLabels, Rng& rng)
      : f_(f), scene_(scene), labels_(materialLabels), rng_(rng) {}

  struct Aborted {};

  /// Builds one body from `spec` at `ptr`; `offset` is added to its position.
  /// `filled`, if given, receives the body with every default written out (provenance).
  BodyId build(const json& spec, const std::string& ptr, const Vector3r& offset, bool positionRequired,
               json* filled = nullptr) {
    auto& diag = f_.diagnostics();
    const std::size_t before = diag.problems().size();
    if (!spec.is_object()) {
      diag.error(ptr,
                 "a body must be an object with 'shape', 'material' and 'pos', or a generator "
                 "{\"generate\": ...}, not " +
                     jsonTypeName(spec));
      return -1;
    }
    static const std::vector<std::string> keys = {"shape",  "material", "pos",         "ori",   "vel",
                                                  "angVel", "fixed",    "blockedDOFs", "color", "label"};
    for (auto it = spec.begin(); it != spec.end(); ++it) {
      if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) {
        std::string msg = "unknown body key '" + it.key() + "';" + didYouMean(it.key(), keys);
        if (msg.back() == ';') msg.pop_back();
        diag.error(ptr + "/" + pointerEscape(it.key()), msg + " (valid: " + joinNames(keys) + ")");
      }
    }
    auto shapeIt = spec.find("shape");
    std::shared_ptr<Shape> shape;
    if (shapeIt == spec.end()) {
      diag.error(ptr,
                 "missing required key 'shape' (registered shapes: " + joinNames(f_.lookupNames(Kind::Shape)) + ")");
    } else {
      json filledShape;
      shape = std::dynamic_pointer_cast<Shape>(f_.build(Kind::Shape, *shapeIt, ptr + "/shape", &filledShape));
      if (filled != nullptr) (*filled)["shape"] = filledShape;
    }
    int material = resolveMaterial(spec, ptr);
    Vector3r pos = offset;
    if (auto p = spec.find("pos"); p != spec.end()) {
      if (auto v = vec3(*p, ptr + "/pos", "'pos'")) pos += *v;
    } else if (positionRequired) {
      diag.error(ptr, "missing required key 'pos' (the body's position [x, y, z] in m)");
    }
    Quaternionr ori = Quaternionr::Identity();
    if (auto o = spec.find("ori"); o != spec.end()) {
      if (o->is_string() && stripped(o->get<std::string>()) == "randomOrientation()") {
        ori = randomOrientation();
      } else if (auto q = f_.numbers(*o, ptr + "/ori", 4, "'ori' (quaternion w, x, y, z)")) {
        const Quaternionr qq((*q)[0], (*q)[1], (*q)[2], (*q)[3]);
        if (qq.norm() == 0)
          diag.error(ptr + "/ori", "'ori' is a zero quaternion");
        else
          ori = qq.normalized();
      }
    }
    Vector3r vel = Vector3r::Zero(), angVel = Vector3r::Zero(), color(0.5, 0.5, 0.5);
    if (auto v = spec.find("vel"); v != spec.end()) {
      if (auto x = vec3(*v, ptr + "/vel", "'vel'")) vel = *x;
    }
    if (auto v = spec.find("angVel"); v != spec.end()) {
      if (auto x = vec3(*v, ptr + "/angVel", "'angVel'")) angVel = *x;
    }
    if (auto v = spec.find("color"); v != spec.end()) {
      if (auto x = vec3(*v, ptr + "/color", "'color'")) color = *x;
    }
    std::optional<bool> fixed;
    if (auto v = spec.find("fixed"); v != spec.end()) {
      if (!v->is_boolean())
        diag.error(ptr + "/fixed", "'fixed' must be true or false, not " + jsonTypeName(*v));
      else
        fixed = v->get<bool>();
    }
    std::optional<std::uint8_t> blocked;
    if (auto v = spec.find("blockedDOFs"); v != spec.end()) blocked = parseDofs(*v, ptr + "/blockedDOFs");
    std::string label;
    if (auto v = spec.find("label"); v != spec.end()) {
      if (!v->is_string())
        diag.error(ptr + "/label", "'label' must be a string, not " + jsonTypeName(*v));
      else
        label = v->get<std::string>();
    }
    if (diag.problems().size() != before || !shape || material < 0) return -1;
    if (!scene_.materials[static_cast<std::size_t>(material)]) return -1;  // its error is reported already

    auto& b = scene_.bodies;
    const Material& mat = *scene_.materials[static_cast<std::size_t>(material)];
    const BodyId id = b.add(shape, material, pos);
    const auto i = static_cast<std::size_t>(id);
    const MassProperties mp = shape->massProperties(mat.density);
    b.mass[i] = mp.mass;
    b.inertia[i] = mp.inertia;
    b.ori[i] = ori;
    b.vel[i] = vel;
    b.angVel[i] = angVel;
    b.color[i] = color;
    b.label[i] = label;
    std::uint8_t dofs = (fixed.value_or(shape->fixedByDefault())) ? DOF_ALL : DOF_NONE;
    if (blocked) dofs = static_cast<std::uint8_t>(dofs | *blocked);
    if (scene_.dimension == 2) dofs = static_cast<std::uint8_t>(dofs | DOF_Z | DOF_RX | DOF_RY);
    b.blockedDOFs[i] = dofs;
    if (dofs != DOF_ALL && !(mp.mass > 0)) {
      diag.error(ptr, "the body is not fixed but has no mass (" +
                          std::string(shape->volume() > 0 ? "its material's density is 0"
                                                          : "a " + shape->typeName + " has no volume") +
                          "); make it \"fixed\": true" + (shape->volume() > 0 ? " or give it a denser material" : ""));
    }
    // Aspherical bodies start with the angular momentum of their initial spin.
    if (b.aspherical[i]) {
      const Matrix3r R = ori.toRotationMatrix();
      b.angMom[i] = R * mp.inertia.asDiagonal() * R.transpose() * angVel;
    }
    if (filled != nullptr) {
      auto& o = *filled;
      o["material"] = spec.contains("material") ? spec["material"] : json(material);
      o["pos"] = {pos.x(), pos.y(), pos.z()};
      o["ori"] = {ori.w(), ori.x(), ori.y(), ori.z()};
      o["vel"] = {vel.x(), vel.y(), vel.z()};
      o["angVel"] = {angVel.x(), angVel.y(), angVel.z()};
      o["fixed"] = dofs == DOF_ALL;
      std::string letters;
      for (int k = 0; k < 6; ++k) {
        if (dofs & (1u << k)) letters += "xyzXYZ"[k];
      }
      o["blockedDOFs"] = letters;
      o["color"] = {color.x(), color.y(), color.z()};
      o["label"] = label;
    }
    lastRadius_ = shape->boundingRadius();
    ++scene_.bodiesVersion;
    return id;
  }

  // GeneratorContext
  BodyId emit(const Vector3r& offset, const Variables& vars) override {
    auto& expr = f_.expression();
    for (const auto& [k, v] : vars) {
      // Remember what a generator variable shadows, to restore it after the generator.
      if (!shadowed_.count(k)) {
        shadowed_[k] = expr.hasVariable(k) ? std::optional<double>(expr.variable(k)) : std::nullopt;
      }
      expr.setVariable(k, v);
    }
    const BodyId id = build(*template_, templatePtr_, offset, false);
    if (id < 0) throw Aborted{};
    return id;
  }
  double lastBoundingRadius() const override { return lastRadius_; }
  void retractLast() override {
    auto& b = scene_.bodies;
    if (b.size() == 0) return;
    auto pop = [](auto& v) { v.pop_back(); };
    pop(b.pos);
    pop(b.vel);
    pop(b.angVel);
    pop(b.angMom);
    pop(b.force);
    pop(b.torque);
    pop(b.inertia);
    pop(b.ori);
    pop(b.mass);
    pop(b.blockedDOFs);
    pop(b.aspherical);
    pop(b.shape);
    pop(b.shapeType);
    pop(b.material);
    pop(b.aabbMin);
    pop(b.aabbMax);
    pop(b.label);
    pop(b.color);
    ++scene_.bodiesVersion;
  }
  Rng& rng() override { return rng_; }
  int dimension() const override { return scene_.dimension; }

  void setTemplate(const json* t, std::string ptr) {
    template_ = t;
    templatePtr_ = std::move(ptr);
  }
  /// Generator variables (i, j, k, n ...) exist only inside their generator's template.
  void endGenerator() {
    auto& expr = f_.expression();
    for (const auto& [k, old] : shadowed_) {
      if (old)
        expr.setVariable(k, *old);
      else
        expr.removeVariable(k);
    }
    shadowed_.clear();
  }

 private:
  static std::string stripped(std::string s) {
    s.erase(std::remove_if(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c); }), s.end());
    return s;
  }

  /// Uniform on SO(3) (Shoemake's subgroup algorithm).
  Quaternionr randomOrientation() {
    const double u1 = rng_.uniform01(), u2 = rng_.uniform01(), u3 = rng_.uniform01();
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    const double t1 = 2 * std::numbers::pi * u2, t2 = 2 * std::numbers::pi * u3;
    return Quaternionr(b * std::cos(t2), a * std::sin(t1), a * std::cos(t1), b * std::sin(t2)).normalized();
  }

  std::optional<Vector3r> vec3(const json& v, const std::string& ptr, const std::string& what) {
    json in = v;
    if (scene_.dimension == 2 && v.is_array() && v.size() == 2) in.push_back(0.0);
    auto xs = f_.numbers(in, ptr, 3, what);
    if (!xs) return std::nullopt;
    return Vector3r((*xs)[0], (*xs)[1], (*xs)[2]);
  }

  std::optional<std::uint8_t> parseDofs(const json& v, const std::string& ptr) {
    if (!v.is_string()) {
      f_.diagnostics().error(ptr, "'blockedDOFs' must be a string of the letters xyzXYZ, not " + jsonTypeName(v));
      return std::nullopt;
    }
    std::uint8_t bits = 0;
    for (char c : v.get<std::string>()) {
      switch (c) {
        case 'x':
          bits |= DOF_X;
          break;
        case 'y':
          bits |= DOF_Y;
          break;
        case 'z':
          bits |= DOF_Z;
          break;
        case 'X':
          bits |= DOF_RX;
          break;
        case 'Y':
          bits |= DOF_RY;
          break;
        case 'Z':
          bits |= DOF_RZ;
          break;
        default:
          f_.diagnostics().error(ptr, std::string("'blockedDOFs' has the letter '") + c +
                                          "'; use x, y, z (translation) and X, Y, Z (rotation)");
          return std::nullopt;
      }
    }
    return bits;
  }

  int resolveMaterial(const json& spec, const std::string& ptr) {
    auto& diag = f_.diagnostics();
    const int n = static_cast<int>(scene_.materials.size());
    auto it = spec.find("material");
    if (it == spec.end()) {
      // SudoDEM's rule: a body without a material takes the last one defined.
      if (n == 0) {
        diag.error(ptr, "the body has no 'material' and the scene defines no materials");
        return -1;
      }
      return n - 1;
    }
    if (it->is_string()) {
      auto l = labels_.find(it->get<std::string>());
      if (l != labels_.end()) return l->second;
      std::vector<std::string> names;
      for (const auto& [k, v] : labels_) names.push_back(k);
      std::string msg =
          "unknown material label '" + it->get<std::string>() + "';" + didYouMean(it->get<std::string>(), names);
      if (msg.back() == ';') msg.pop_back();
      diag.error(ptr + "/material",
                 msg + (names.empty() ? " (no material has a label)" : " (labels: " + joinNames(names) + ")"));
      return -1;
    }
    if (it->is_number_integer() || it->is_number_unsigned()) {
      const long long k = it->get<long long>();
      if (k < 0 || k >= n) {
        diag.error(ptr + "/material", "material index " + std::to_string(k) + " is out of range (the scene has " +
                                          std::to_string(n) + (n == 1 ? " material)" : " materials)"));
        return -1;
      }
      return static_cast<int>(k);
    }
    diag.error(ptr + "/material", "'material' must be a material label or index, not " + jsonTypeName(*it));
    return -1;
  }

  ComponentFactory& f_;
  Scene& scene_;
  const std::map<std::string, int>& labels_;
  Rng& rng_;
  const json* template_ = nullptr;
  std::map<std::string, std::optional<double>> shadowed_;
  std::string templatePtr_;
  double lastRadius_ = 0;
};

/// Evaluates `variables` in any order (a variable may use others defined in the same object).
void evaluateVariables(const json& vars, Expression& expr, Diagnostics& diag) {
  if (!vars.is_object()) {
    diag.error("/variables", "'variables' must be an object of name: number or expression, not " + jsonTypeName(vars));
    return;
  }
  std::vector<std::string> pending;
  for (auto it = vars.begin(); it != vars.end(); ++it) {
    const std::string& name = it.key();
    bool valid = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_');
    for (char c : name) valid = valid && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    if (!valid) {
      diag.error("/variables/" + pointerEscape(name),
                 "variable names are letters, digits and '_', starting with a letter");
      continue;
    }
    const auto fns = Expression::functionNames();
    if (name == "pi" || name == "e" || std::find(fns.begin(), fns.end(), name) != fns.end()) {
      diag.error("/variables/" + pointerEscape(name),
                 "'" + name + "' is a built-in " + std::string(name == "pi" || name == "e" ? "constant" : "function") +
                     " of expressions; choose another variable name");
      continue;
    }
    if (!it->is_number() && !it->is_string()) {
      diag.error("/variables/" + pointerEscape(name),
                 "a variable must be a number or an expression string, not " + jsonTypeName(*it));
      continue;
    }
    pending.push_back(name);
  }
  std::map<std::string, ExpressionError> lastError;
  while (!pending.empty()) {
    std::vector<std::string> still;
    for (const auto& name : pending) {
      const json& v = vars[name];
      if (v.is_number()) {
        expr.setVariable(name, v.get<double>());
        continue;
      }
      // Unresolved names may be variables defined later in the object: hide those for now.
      try {
        const double x = expr.evaluate(v.get<std::string>());
        if (!std::isfinite(x)) {
          diag.error("/variables/" + pointerEscape(name), "evaluates to a non-finite number");
          continue;
        }
        expr.setVariable(name, x);
      } catch (const ExpressionError& e) {
        lastError.insert_or_assign(name, e);
        still.push_back(name);
      }
    }
    if (still.size() == pending.size()) {
      std::vector<std::string> all;
      for (auto it = vars.begin(); it != vars.end(); ++it) all.push_back(it.key());
      std::vector<std::string> known = all;
      for (const auto& f : Expression::functionNames()) known.push_back(f);
      for (const auto& name : still) expr.markBroken(name);
      for (const auto& name : still) {
        const ExpressionError& e = lastError.at(name);
        // Follow "a needs b" links: a name that leads back to itself is a cycle.
        std::vector<std::string> chain{name};
        std::string next = e.unknownName();
        while (!next.empty() && lastError.count(next) && std::find(chain.begin(), chain.end(), next) == chain.end()) {
          chain.push_back(next);
          next = lastError.at(next).unknownName();
        }
        const std::string ptr = "/variables/" + pointerEscape(name);
        if (!next.empty() && std::find(chain.begin(), chain.end(), next) != chain.end()) {
          std::string path;
          for (const auto& c : chain) path += c + " -> ";
          diag.error(ptr, "'" + name +
                              "' cannot be evaluated: the variables are defined through each other (a cycle: " + path +
                              next + ")");
        } else if (!e.unknownName().empty() && !lastError.count(e.unknownName())) {
          std::string msg = "unknown name '" + e.unknownName() + "' in \"" + vars[name].get<std::string>() + "\";" +
                            didYouMean(e.unknownName(), known);
          if (msg.back() == ';') msg.pop_back();
          diag.error(ptr, msg + " (variables: " + joinNames(all) + ")");
        } else if (e.unknownName().empty()) {
          diag.error(ptr, e.what());
        }
      }
      return;
    }
    pending = std::move(still);
  }
}

}  // namespace

std::unique_ptr<Simulation> SceneLoader::load(const json& doc, const std::string& fileName) const {
  return build(doc, fileName, nullptr);
}

std::unique_ptr<Simulation> SceneLoader::resume(const json& ckpt, const std::string& fileName) const {
  json doc;
  try {
    doc = ckpt.at("scene");
    // The engines and materials as they were when the checkpoint was written (a stage's
    // `set` or SetFriction may have changed them); the bodies come from the checkpoint.
    json engines = json::array();
    for (const auto& e : ckpt.at("engines")) engines.push_back(e.at("parameters"));
    doc["engines"] = engines;
    doc["materials"] = ckpt.at("materials");
  } catch (const json::exception& e) {
    throw InputError(fileName, "", std::string("the checkpoint is damaged (") + e.what() + ")");
  }
  return build(doc, fileName, &ckpt);
}

namespace {

std::string misspelt(const std::string& what, const std::string& key, const std::vector<std::string>& valid) {
  std::string msg = "unknown " + what + " '" + key + "';" + didYouMean(key, valid);
  if (msg.back() == ';') msg.pop_back();
  return msg + " (valid: " + joinNames(valid) + ")";
}

}  // namespace

void SceneLoader::parseStages(const json& v, ComponentFactory& factory, Simulation& sim, Diagnostics& diag) const {
  Scene& scene = sim.scene;
  if (!v.is_array() || v.empty()) {
    diag.error("/stages", "'stages' must be a non-empty array of stages, not " +
                              (v.is_array() ? std::string("an empty array") : jsonTypeName(v)));
    return;
  }
  std::vector<std::string> engineLabels;
  for (const auto& e : scene.engines) {
    if (!e->label.empty()) engineLabels.push_back(e->label);
  }
  // Each engine's parameters as the stages change them, in stage order.
  std::map<Engine*, json> current;
  std::set<Engine*> probed;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string ptr = "/stages/" + std::to_string(i);
    const json& st = v[i];
    Stage stage;
    if (!st.is_object()) {
      diag.error(ptr, "a stage must be an object with 'until' (and optionally 'label', 'set', 'actions'), not " +
                          jsonTypeName(st));
      continue;
    }
    static const std::vector<std::string> keys = {"label", "description", "set", "actions", "until"};
    for (auto it = st.begin(); it != st.end(); ++it) {
      if (std::find(keys.begin(), keys.end(), it.key()) == keys.end())
        diag.error(ptr + "/" + pointerEscape(it.key()), misspelt("stage key", it.key(), keys));
    }
    if (auto l = st.find("label"); l != st.end()) {
      if (!l->is_string())
        diag.error(ptr + "/label", "'label' must be a string, not " + jsonTypeName(*l));
      else
        stage.label = l->get<std::string>();
    }
    if (auto d = st.find("description"); d != st.end() && !d->is_string())
      diag.error(ptr + "/description", "'description' must be a string, not " + jsonTypeName(*d));

    // until
    auto u = st.find("until");
    if (u == st.end()) {
      diag.error(ptr,
                 "missing required key 'until' ({\"iterations\": N}, {\"time\": T} or {\"event\": \"label.name\"}; "
                 "several end the stage at the first that holds)");
    } else if (!u->is_object() || u->empty()) {
      diag.error(ptr + "/until",
                 "'until' must be an object with 'iterations', 'time' and/or 'event', not " + u->dump());
    } else {
      static const std::vector<std::string> ukeys = {"iterations", "time", "event"};
      for (auto it = u->begin(); it != u->end(); ++it) {
        const std::string up = ptr + "/until/" + pointerEscape(it.key());
        if (it.key() == "iterations") {
          if (auto n = factory.integer(*it, up, "'iterations'")) {
            if (*n < 0)
              diag.error(up, "'iterations' must be >= 0");
            else
              stage.iterations = *n;
          }
        } else if (it.key() == "time") {
          if (auto t = factory.number(*it, up, "'time'")) {
            if (*t < 0)
              diag.error(up, "'time' must be >= 0");
            else
              stage.time = *t;
          }
        } else if (it.key() == "event") {
          std::vector<json> evs;
          if (it->is_array())
            evs.assign(it->begin(), it->end());
          else
            evs.push_back(*it);
          for (std::size_t k = 0; k < evs.size(); ++k) {
            if (!evs[k].is_string() || evs[k].get<std::string>().empty()) {
              diag.error(it->is_array() ? up + "/" + std::to_string(k) : up,
                         "an event is a non-empty string such as \"triax.consolidated\", not " + evs[k].dump());
            } else {
              stage.events.push_back(evs[k].get<std::string>());
            }
          }
        } else {
          diag.error(up, misspelt("'until' condition", it.key(), ukeys));
        }
      }
    }

    // set
    if (auto sv = st.find("set"); sv != st.end()) {
      if (!sv->is_object()) {
        diag.error(ptr + "/set",
                   "'set' must be an object of \"<engine label>.<parameter>\": value, not " + jsonTypeName(*sv));
      } else {
        for (auto it = sv->begin(); it != sv->end(); ++it) {
          const std::string sp = ptr + "/set/" + pointerEscape(it.key());
          const std::string& key = it.key();
          const auto dot = key.rfind('.');
          if (dot == std::string::npos || dot == 0 || dot + 1 == key.size()) {
            diag.error(sp, "'set' keys are \"<engine label>.<parameter>\" (e.g. \"triax.dead\"), not '" + key + "'");
            continue;
          }
          const std::string label = key.substr(0, dot), param = key.substr(dot + 1);
          Engine* e = scene.findEngine(label);
          if (e == nullptr) {
            std::string msg = "no engine has the label '" + label + "';" + didYouMean(label, engineLabels);
            if (msg.back() == ';') msg.pop_back();
            diag.error(sp, msg + (engineLabels.empty() ? " (no engine has a label)"
                                                       : " (engine labels: " + joinNames(engineLabels) + ")"));
            continue;
          }
          const TypeInfo* type = registry_.find(e->typeName);
          if (type == nullptr) continue;
          const ParamSpec* spec = type->schema.find(param);
          if (spec == nullptr) {
            std::vector<std::string> names;
            for (const auto& ps : type->schema.params()) names.push_back(ps.name);
            diag.error(sp, misspelt("parameter of " + e->typeName + " '" + label + "':", param, names));
            continue;
          }
          if (spec->type == ParamType::Component || spec->type == ParamType::ComponentList || param == "label") {
            diag.error(sp, "'" + param + "' of " + e->typeName +
                               " cannot be changed by a stage (only values, not components or labels)");
            continue;
          }
          Stage::Set set;
          set.engine = e;
          set.key = param;
          set.pointer = sp;
          if (param == "dead") {
            if (!it->is_boolean()) {
              diag.error(sp, "'dead' must be true or false, not " + jsonTypeName(*it));
              continue;
            }
            set.value = *it;
            if (!current.count(e)) current[e] = e->parameters;
            current[e]["dead"] = *it;
            stage.sets.push_back(std::move(set));
            continue;
          }
          // Validate the engine's parameters with this value, values only.
          TypeInfo valuesOnly = *type;
          valuesOnly.schema = type->schema.withoutComponents();
          if (!current.count(e)) current[e] = e->parameters;
          json obj = current[e];
          std::set<std::string> componentKeys;
          for (const auto& ps : type->schema.params()) {
            if (ps.type == ParamType::Component || ps.type == ParamType::ComponentList) componentKeys.insert(ps.name);
          }
          if (!probed.count(e)) {
            probed.insert(e);
            // A type that takes new parameters re-applies unchanged ones as a no-op: this
            // learns, before the run, whether it takes them at all.
            const std::size_t before = diag.problems().size();
            auto now = factory.validate(valuesOnly, obj, sp, componentKeys);
            if (diag.problems().size() == before && now && !e->applyParams(*now)) {
              diag.error(sp, e->typeName + " '" + label + "': '" + param +
                                 "' cannot be changed after construction (the type takes no new parameters while the "
                                 "scene runs; only 'dead' can be set)");
              continue;
            }
          }
          obj[param] = *it;
          const std::size_t before = diag.problems().size();
          auto merged = factory.validate(valuesOnly, obj, ptr + "/set", componentKeys);
          diag.repoint(before, ptr + "/set/" + pointerEscape(param), sp);
          if (!merged) continue;
          set.value = merged->values()[param];
          set.merged = *merged;
          json mj = merged->values();
          for (const auto& k : componentKeys) {
            if (obj.contains(k)) mj[k] = obj[k];
          }
          mj["type"] = e->typeName;
          if (obj.contains("label")) mj["label"] = obj["label"];
          set.mergedJson = mj;
          current[e] = mj;
          stage.sets.push_back(std::move(set));
        }
      }
    }

    // actions
    if (auto av = st.find("actions"); av != st.end()) {
      if (!av->is_array()) {
        diag.error(ptr + "/actions", "'actions' must be an array of actions, not " + jsonTypeName(*av));
      } else {
        for (std::size_t j = 0; j < av->size(); ++j) {
          auto a = std::dynamic_pointer_cast<Action>(
              factory.build(Kind::Action, (*av)[j], ptr + "/actions/" + std::to_string(j)));
          if (a) stage.actions.push_back(a);
        }
      }
    }
    sim.stages.push_back(std::move(stage));
  }
}

std::unique_ptr<Simulation> SceneLoader::build(const json& doc, const std::string& fileName,
                                               const json* resumeFrom) const {
  Diagnostics diag(fileName);
  if (!doc.is_object()) {
    diag.error("", "a scene must be a JSON object, not " + jsonTypeName(doc));
    diag.throwIfAny();
  }
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    const auto& keys = topLevelKeys();
    if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) {
      std::string msg = "unknown top-level key '" + it.key() + "';" + didYouMean(it.key(), keys);
      if (msg.back() == ';') msg.pop_back();
      diag.error("/" + pointerEscape(it.key()), msg + " (valid: " + joinNames(keys) + ")");
    }
  }
  auto sim = std::make_unique<Simulation>();
  Scene& scene = sim->scene;
  scene.sceneFile = fileName;

  if (auto v = doc.find("sudodem"); v == doc.end()) {
    diag.error("", "missing required key 'sudodem' (the scene format version; write \"sudodem\": 1)");
  } else if (!v->is_number_integer() || v->get<long long>() != 1) {
    diag.error("/sudodem", "this program reads scene format version 1, not " + v->dump());
  }
  if (auto v = doc.find("description"); v != doc.end() && !v->is_string()) {
    diag.error("/description", "'description' must be a string, not " + jsonTypeName(*v));
  }
  if (auto v = doc.find("dimension"); v != doc.end()) {
    if (!v->is_number_integer() || (v->get<long long>() != 2 && v->get<long long>() != 3)) {
      diag.error("/dimension", "'dimension' must be 2 or 3, not " + v->dump());
    } else {
      scene.dimension = static_cast<int>(v->get<long long>());
    }
  }
  if (auto v = doc.find("seed"); v != doc.end()) {
    if (!v->is_number_integer() && !v->is_number_unsigned())
      diag.error("/seed", "'seed' must be a non-negative integer, not " + v->dump());
    else if (v->is_number_integer() && v->get<long long>() < 0)
      diag.error("/seed", "'seed' must be a non-negative integer, not " + v->dump());
    else
      scene.seed = v->get<std::uint64_t>();
  }
  // Where the bodies come from: the scene, or a checkpoint (resumed, or "start").
  const json* ckpt = resumeFrom;
  const bool resuming = resumeFrom != nullptr;
  json startCkpt;
  std::string ckptPtr = "";
  if (auto v = doc.find("start"); v != doc.end() && !resuming) {
    ckptPtr = "/start/checkpoint";
    if (!v->is_object()) {
      diag.error("/start", "'start' must be {\"checkpoint\": \"file.sdck\"}, not " + jsonTypeName(*v));
    } else {
      static const std::vector<std::string> skeys = {"checkpoint"};
      for (auto it = v->begin(); it != v->end(); ++it) {
        if (it.key() != "checkpoint")
          diag.error("/start/" + pointerEscape(it.key()), misspelt("'start' key", it.key(), skeys));
      }
      auto c = v->find("checkpoint");
      if (c == v->end()) {
        diag.error("/start", "missing required key 'checkpoint' (the checkpoint file to start from)");
      } else if (!c->is_string() || c->get<std::string>().empty()) {
        diag.error("/start/checkpoint", "'checkpoint' must be a file name, not " + c->dump());
      } else {
        try {
          startCkpt = CheckpointFile::read(c->get<std::string>());
          ckpt = &startCkpt;
        } catch (const InputError& e) {
          for (const auto& p : e.problems()) diag.error("/start/checkpoint", p.file + ": " + p.message);
        }
      }
    }
  }
  if (resuming) ckptPtr = "";
  if (doc.contains("stages") && doc.contains("run")) {
    diag.error("/run", "a scene has either 'run' or 'stages', not both (a stage has its own 'until')");
  }
  if (auto v = doc.find("plugins"); v != doc.end()) {
    if (!v->is_array() || !std::all_of(v->begin(), v->end(), [](const json& x) { return x.is_string(); })) {
      diag.error("/plugins", "'plugins' must be an array of plugin names");
    }
  }

  Rng rng(scene.seed);
  Expression expr;
  expr.setRng(&rng);
  if (auto v = doc.find("variables"); v != doc.end()) evaluateVariables(*v, expr, diag);

  ComponentFactory factory(registry_, diag, expr, scene.dimension);

  if (auto v = doc.find("dt"); v == doc.end()) {
    diag.error("", "missing required key 'dt' (the time step in s)");
  } else if (auto dt = factory.number(*v, "/dt", "'dt'")) {
    if (*dt <= 0)
      diag.error("/dt", "'dt' must be > 0, not " + v->dump());
    else
      scene.dt = *dt;
  }

  json resolved = doc;

  // Materials.
  std::map<std::string, int> labels;
  // Starting from a checkpoint: its materials keep their indices; a scene material with
  // the label of one of them replaces its parameters (same type), the others are appended.
  json mergedMaterials;
  std::vector<std::string> materialPtrs;
  const json* materialList = nullptr;
  if (auto v = doc.find("materials"); v != doc.end()) materialList = &*v;
  if (ckpt != nullptr && !resuming) {
    mergedMaterials = json::array();
    try {
      for (const auto& m : ckpt->at("materials")) {
        mergedMaterials.push_back(m);
        materialPtrs.push_back(ckptPtr);
      }
    } catch (const json::exception&) {
      diag.error(ckptPtr, "the checkpoint's materials cannot be read");
    }
    if (materialList != nullptr && materialList->is_array()) {
      for (std::size_t i = 0; i < materialList->size(); ++i) {
        const json& m = (*materialList)[i];
        const std::string mp = "/materials/" + std::to_string(i);
        bool replaced = false;
        if (m.is_object() && m.contains("label") && m["label"].is_string() && !m["label"].get<std::string>().empty()) {
          for (std::size_t k = 0; k < mergedMaterials.size(); ++k) {
            const json& old = mergedMaterials[k];
            if (!old.is_object() || old.value("label", std::string()) != m["label"].get<std::string>()) continue;
            if (m.value("type", std::string()) != old.value("type", std::string())) {
              diag.error(mp + "/type",
                         "material '" + m["label"].get<std::string>() + "' is a " +
                             old.value("type", std::string("?")) +
                             " in the checkpoint; a scene that starts from it may change its parameters, not its type");
            }
            mergedMaterials[k] = m;
            materialPtrs[k] = mp;
            replaced = true;
            break;
          }
        }
        if (!replaced) {
          mergedMaterials.push_back(m);
          materialPtrs.push_back(mp);
        }
      }
    }
    materialList = &mergedMaterials;
  }
  if (materialList != nullptr) {
    const json* v = materialList;
    if (!v->is_array()) {
      diag.error("/materials", "'materials' must be an array of materials, not " + jsonTypeName(*v));
    } else {
      for (std::size_t i = 0; i < v->size(); ++i) {
        const std::string ptr = i < materialPtrs.size() ? materialPtrs[i] : "/materials/" + std::to_string(i);
        json filled;
        auto m = std::dynamic_pointer_cast<Material>(factory.build(Kind::Material, (*v)[i], ptr, &filled));
        if (!m) {
          // Keep indices and labels, so that bodies using this material are not also
          // reported as referring to an unknown one.
          const json& spec = (*v)[i];
          if (spec.is_object() && spec.contains("label") && spec["label"].is_string()) {
            labels.emplace(spec["label"].get<std::string>(), static_cast<int>(i));
          }
        } else {
          if (ckpt == nullptr || resuming) resolved["materials"][i] = filled;
          if (!m->label.empty()) {
            if (labels.count(m->label)) diag.error(ptr + "/label", "material label '" + m->label + "' is used twice");
            labels[m->label] = static_cast<int>(i);
          }
          m->index = static_cast<int>(i);
          const auto mats = registry_.namesOfKind(Kind::Material);
          m->materialType = static_cast<int>(std::find(mats.begin(), mats.end(), m->typeName) - mats.begin());
        }
        scene.materials.push_back(m);
      }
    }
  }

  // Shapes get their dispatch index from the registry's order.
  const auto shapeNames = registry_.namesOfKind(Kind::Shape);

  // Bodies: the checkpoint's first (with their ids), then the scene's (not when resuming:
  // the checkpoint holds them all).
  if (ckpt != nullptr) {
    if (diag.ok()) CheckpointFile::restoreBodies(*ckpt, scene, factory, ckptPtr);
    try {
      const int d = ckpt->at("header").at("dimension").get<int>();
      if (d != scene.dimension)
        diag.error(resuming ? "" : "/dimension", "the checkpoint is a " + std::to_string(d) + "D scene, this one is " +
                                                     std::to_string(scene.dimension) + "D");
    } catch (const json::exception&) {
      diag.error(ckptPtr, "the checkpoint has no header");
    }
  }
  if (auto v = doc.find("bodies"); v != doc.end() && !resuming) {
    if (!v->is_array()) {
      diag.error("/bodies", "'bodies' must be an array, not " + jsonTypeName(*v));
    } else {
      BodyBuilder builder(factory, scene, labels, rng);
      for (std::size_t i = 0; i < v->size(); ++i) {
        const std::string ptr = "/bodies/" + std::to_string(i);
        const json& spec = (*v)[i];
        if (spec.is_object() && spec.contains("generate")) {
          json genSpec = spec;
          genSpec["type"] = spec["generate"];
          genSpec.erase("generate");
          genSpec.erase("body");
          if (!spec.contains("body")) {
            diag.error(ptr, "a generator needs a 'body' template (shape, material, ...)");
            continue;
          }
          // Errors in the generator's own keys point at 'generate' rather than 'type'.
          const std::size_t before = diag.problems().size();
          json filledGen;
          auto gen = std::dynamic_pointer_cast<Generator>(factory.build(Kind::Generator, genSpec, ptr, &filledGen));
          if (gen) {
            filledGen["generate"] = filledGen["type"];
            filledGen.erase("type");
            filledGen["body"] = spec["body"];
            resolved["bodies"][i] = filledGen;
          }
          diag.repoint(before, ptr + "/type", ptr + "/generate");
          if (!gen) continue;
          builder.setTemplate(&spec["body"], ptr + "/body");
          struct End {
            BodyBuilder& b;
            ~End() { b.endGenerator(); }
          } end{builder};
          try {
            gen->generate(builder);
          } catch (const BodyBuilder::Aborted&) {
          } catch (const InputError& e) {
            for (const auto& p : e.problems()) diag.error(ptr + p.pointer, p.message);
          } catch (const ParamError& e) {
            diag.error(ptr + e.pointer(), gen->typeName + ": " + e.what());
          } catch (const std::invalid_argument& e) {
            diag.error(ptr, gen->typeName + ": " + e.what());
          }
          continue;
        }
        json filledBody = json::object();
        if (builder.build(spec, ptr, Vector3r::Zero(), true, &filledBody) >= 0) resolved["bodies"][i] = filledBody;
      }
    }
  }
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    auto& s = *scene.bodies.shape[i];
    s.shapeType = static_cast<int>(std::find(shapeNames.begin(), shapeNames.end(), s.typeName) - shapeNames.begin());
    scene.bodies.shapeType[i] = s.shapeType;
  }

  // Engines.
  Dispatcher::Where where;
  if (auto v = doc.find("engines"); v != doc.end()) {
    if (!v->is_array()) {
      diag.error("/engines", "'engines' must be an array, not " + jsonTypeName(*v));
    } else {
      for (std::size_t i = 0; i < v->size(); ++i) {
        const std::string ptr = "/engines/" + std::to_string(i);
        json filled;
        auto e = std::dynamic_pointer_cast<Engine>(factory.build(Kind::Engine, (*v)[i], ptr, &filled));
        if (!e) continue;
        resolved["engines"][i] = filled;
        // Point dispatch problems at the list the user wrote, or at the engine that would hold it.
        auto listed = [&](const char* key) {
          const auto& spec = (*v)[i];
          return spec.is_object() && spec.contains(key) ? ptr + "/" + key : ptr;
        };
        if (filled.contains("bounders")) where.bound = listed("bounders");
        if (e->typeName == "InteractionLoop") {
          where.geom = listed("geometry");
          where.phys = listed("physics");
          where.law = listed("laws");
        }
        scene.engines.push_back(e);
      }
    }
  }
  // Labels must be unique: recorders and stages find engines by label.
  {
    std::map<std::string, std::size_t> seen;
    for (std::size_t i = 0; i < scene.engines.size(); ++i) {
      const auto& l = scene.engines[i]->label;
      if (l.empty()) continue;
      if (seen.count(l))
        diag.error("/engines/" + std::to_string(i) + "/label", "engine label '" + l + "' is used twice");
      seen[l] = i;
    }
  }

  // Run length.
  if (auto v = doc.find("run"); v != doc.end()) {
    if (!v->is_object() || v->size() != 1 || !(v->contains("iterations") || v->contains("time"))) {
      diag.error("/run", "'run' must be {\"iterations\": N} or {\"time\": T}, not " + v->dump());
    } else if (v->contains("iterations")) {
      if (auto n = factory.integer((*v)["iterations"], "/run/iterations", "'iterations'")) {
        if (*n < 0)
          diag.error("/run/iterations", "'iterations' must be >= 0");
        else
          sim->limit.iterations = *n;
      }
    } else if (auto t = factory.number((*v)["time"], "/run/time", "'time'")) {
      if (*t < 0)
        diag.error("/run/time", "'time' must be >= 0");
      else
        sim->limit.time = *t;
    }
  } else if (!doc.contains("stages")) {
    diag.error("", "missing key 'run' ({\"iterations\": N} or {\"time\": T}) or 'stages': how long to run");
  }
  if (auto v = doc.find("stages"); v != doc.end()) parseStages(*v, factory, *sim, diag);

  diag.throwIfAny();

  // Dispatch tables: from the functors the scene lists, else from the registry.
  Dispatcher::Functors listed;
  listed.bound = factory.builtOfKind(Kind::BoundFunctor);
  listed.geom = factory.builtOfKind(Kind::GeomFunctor);
  listed.phys = factory.builtOfKind(Kind::PhysFunctor);
  listed.law = factory.builtOfKind(Kind::LawFunctor);
  sim->dispatcher.build(registry_, scene, std::move(listed), diag, where);
  diag.throwIfAny();
  for (auto& e : scene.engines) {
    if (auto* il = dynamic_cast<InteractionLoop*>(e.get())) il->setDispatcher(&sim->dispatcher);
  }
  if (ckpt != nullptr) {
    CheckpointFile::restoreContacts(*ckpt, *sim, diag, ckptPtr);
    try {
      const json& h = ckpt->at("header");
      // SudoDEM's O.load keeps the step count and time; a scene that starts from a
      // checkpoint continues them with its own dt.
      scene.iter = h.at("iter").get<long long>();
      scene.time = h.at("time").get<Real>();
      scene.bodiesVersion = h.at("bodiesVersion").get<std::uint64_t>() + (resuming ? 0 : 1);
      if (resuming) {
        if (ckpt->contains("sceneFile") && (*ckpt)["sceneFile"].is_string())
          scene.sceneFile = (*ckpt)["sceneFile"].get<std::string>();
        scene.dt = h.at("dt").get<Real>();
        scene.seed = h.at("seed").get<std::uint64_t>();
        scene.events = h.at("events").get<std::set<std::string>>();
        const json& pr = ckpt->at("progress");
        sim->position.stage = pr.at("stage").get<std::size_t>();
        sim->position.stageStarted = pr.at("stageStarted").get<bool>();
        sim->position.actionsDone = pr.at("actionsDone").get<std::size_t>();
        sim->position.stageSteps = pr.at("stageSteps").get<long long>();
        sim->position.runSteps = pr.at("runSteps").get<long long>();
        if (!sim->stages.empty() && sim->position.stage > sim->stages.size())
          diag.error("", "the checkpoint's stage index is beyond the scene's stages");
        const json& es = ckpt->at("engines");
        if (es.size() != scene.engines.size()) {
          diag.error("", "the checkpoint has " + std::to_string(es.size()) + " engines, the scene " +
                             std::to_string(scene.engines.size()));
        } else {
          for (std::size_t i = 0; i < es.size(); ++i) {
            try {
              scene.engines[i]->dead = es[i].at("dead").get<bool>();
              scene.engines[i]->loadState(es[i].at("state"));
            } catch (const std::exception& e) {
              diag.error("/engines/" + std::to_string(i),
                         "the checkpoint's state of " + scene.engines[i]->typeName + " cannot be loaded: " + e.what());
            }
          }
        }
      }
    } catch (const json::exception& e) {
      diag.error(ckptPtr, std::string("the checkpoint is damaged (") + e.what() + ")");
    }
    diag.throwIfAny();
  }
  resolved["seed"] = scene.seed;
  resolved["dimension"] = scene.dimension;
  sim->resolved = std::move(resolved);
  return sim;
}

}  // namespace sudodem

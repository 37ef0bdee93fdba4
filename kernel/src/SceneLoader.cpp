// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/SceneLoader.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

#include "sudodem/BodySource.hpp"
#include "sudodem/Engine.hpp"
#include "sudodem/Generator.hpp"
#include "sudodem/Log.hpp"
#include "sudodem/Material.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/Shape.hpp"
#include "sudodem/kernel/BodyBuilder.hpp"
#include "sudodem/kernel/CheckpointFile.hpp"
#include "sudodem/kernel/ComponentFactory.hpp"
#include "sudodem/kernel/CriticalTimeStep.hpp"
#include "sudodem/kernel/Diagnostics.hpp"
#include "sudodem/kernel/Expression.hpp"
#include "sudodem/kernel/InteractionLoop.hpp"
#include "sudodem/kernel/JsonReader.hpp"
#include "sudodem/kernel/RuntimeInsertion.hpp"
#include "sudodem/kernel/SceneSchema.hpp"
#include "sudodem/kernel/StageParser.hpp"
#include "sudodem/kernel/VariableResolver.hpp"

namespace sudodem {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {
// Six digits: enough to compare a time step with the critical one.
std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}
}  // namespace

json SceneLoader::parse(const std::string& text, const std::string& fileName) {
  return JsonReader::parse(text, fileName);
}

json SceneLoader::readFile(const fs::path& file) { return JsonReader::readFile(file); }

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

std::unique_ptr<Simulation> SceneLoader::build(const json& doc, const std::string& fileName,
                                               const json* resumeFrom) const {
  Diagnostics diag(fileName);
  if (!doc.is_object()) {
    diag.error("", "a scene must be a JSON object, not " + jsonTypeName(doc));
    diag.throwIfAny();
  }
  auto sim = std::make_unique<Simulation>();
  Scene& scene = sim->scene;
  scene.sceneFile = fileName;
  const SceneSchema& top = SceneSchema::scene();

  // The keys that need the variables, the materials or the engines are checked once those exist.
  std::map<std::string, ComponentFactory::Check> checks;
  checks["sudodem"] = [&diag](const json& v, const std::string& p) -> std::optional<json> {
    if (v.is_number_integer() && v.get<long long>() == 1) return v;
    diag.error(p, "this program reads scene format version 1, not " + v.dump());
    return std::nullopt;
  };
  checks["dimension"] = [&diag, &scene](const json& v, const std::string& p) -> std::optional<json> {
    if (!v.is_number_integer() || (v.get<long long>() != 2 && v.get<long long>() != 3)) {
      diag.error(p, "'dimension' must be 2 or 3, not " + v.dump());
      return std::nullopt;
    }
    scene.dimension = static_cast<int>(v.get<long long>());
    return v;
  };
  checks["seed"] = [&diag, &scene](const json& v, const std::string& p) -> std::optional<json> {
    if ((!v.is_number_integer() && !v.is_number_unsigned()) || (v.is_number_integer() && v.get<long long>() < 0)) {
      diag.error(p, "'seed' must be a non-negative integer, not " + v.dump());
      return std::nullopt;
    }
    scene.seed = v.get<std::uint64_t>();
    return v;
  };
  Rng rng(0);
  Expression expr;
  expr.setRng(&rng);
  ComponentFactory factory(registry_, diag, expr, scene.dimension);
  factory.validateObject(top, doc, "", checks,
                         {"variables", "dt", "materials", "bodies", "engines", "run", "stages", "start"});
  factory.setDimension(scene.dimension);
  rng.reseed(scene.seed);

  // Where the bodies come from: the scene, or a checkpoint (resumed, or "start").
  const json* ckpt = resumeFrom;
  const bool resuming = resumeFrom != nullptr;
  json startCkpt;
  std::string ckptPtr = "";
  if (auto v = doc.find("start"); v != doc.end() && !resuming) {
    ckptPtr = "/start/checkpoint";
    std::map<std::string, ComponentFactory::Check> startChecks;
    startChecks["checkpoint"] = [&diag](const json& c, const std::string& p) -> std::optional<json> {
      if (c.is_string() && !c.get<std::string>().empty()) return c;
      diag.error(p, "'checkpoint' must be a file name, not " + c.dump());
      return std::nullopt;
    };
    if (auto start = factory.validateObject(SceneSchema::start(), *v, "/start", startChecks)) {
      try {
        // Relative to the scene file's directory, so that a scene does not depend on the
        // directory it is run from.
        fs::path file = start->values()["checkpoint"].get<std::string>();
        if (file.is_relative()) file = (fs::path(fileName).parent_path() / file).lexically_normal();
        startCkpt = CheckpointFile::read(file);
        ckpt = &startCkpt;
      } catch (const InputError& e) {
        for (const auto& p : e.problems()) diag.error("/start/checkpoint", p.file + ": " + p.message);
      }
    }
  }
  if (resuming) ckptPtr = "";

  if (auto v = doc.find("variables"); v != doc.end()) VariableResolver(expr, diag).resolve(*v, "/variables");
  // {"auto": f} and expressions with PWaveTimeStep() need the bodies: evaluated once they exist.
  const json* dtAfterBodies = nullptr;
  if (auto v = doc.find("dt"); v != doc.end()) {
    if (v->is_object() || (v->is_string() && v->get<std::string>().find("PWaveTimeStep") != std::string::npos)) {
      dtAfterBodies = &*v;
    } else if (auto dt = factory.value(*top.schema.find("dt"), *v, "/dt")) {
      scene.dt = dt->get<Real>();
    }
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
    BodyBuilder builder(factory, scene, labels, rng);
    builder.buildAll(*v, "/bodies", resolved["bodies"]);
  }
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    auto& s = *scene.bodies.shape[i];
    s.shapeType = static_cast<int>(std::find(shapeNames.begin(), shapeNames.end(), s.typeName) - shapeNames.begin());
    scene.bodies.shapeType[i] = s.shapeType;
  }

  std::optional<CriticalTimeStep> crit;
  auto critical = [&]() -> const CriticalTimeStep& {
    if (!crit) crit = CriticalTimeStep::of(scene);
    return *crit;
  };
  if (dtAfterBodies != nullptr && diag.ok()) {
    const json& v = *dtAfterBodies;
    if (v.is_object()) {
      for (const auto& [k, x] : v.items()) {
        if (k != "auto")
          diag.error("/dt/" + pointerEscape(k), unknownNameMessage("unknown 'dt' key", k, "", {"auto"}, "valid"));
      }
      if (!v.contains("auto")) {
        diag.error("/dt", "'dt' must be a number, an expression or {\"auto\": safety factor}");
      } else if (auto f = factory.number(v["auto"], "/dt/auto", "'auto'")) {
        if (*f <= 0) {
          diag.error("/dt/auto", "'auto' (the safety factor) must be > 0, not " + v["auto"].dump());
        } else if (!critical().limited()) {
          diag.error("/dt/auto", std::string("\"dt\": {\"auto\": ...} needs the critical time step, but ") +
                                     CriticalTimeStep::unlimitedReason() + "; give dt as a number");
        } else {
          scene.dt = *f * critical().dt;
          log::info(fileName + ": dt = " + shortNumber(scene.dt) + " s (" + shortNumber(*f) +
                    " times the critical time step " + shortNumber(critical().dt) + " s, " + critical().how + ")");
        }
      }
    } else {
      expr.setCriticalTimeStep([&critical]() {
        if (!critical().limited())
          throw std::runtime_error(std::string("PWaveTimeStep() is undefined: ") + CriticalTimeStep::unlimitedReason());
        return critical().dt;
      });
      if (auto dt = factory.value(*top.schema.find("dt"), v, "/dt")) scene.dt = dt->get<Real>();
      expr.setCriticalTimeStep({});
    }
    // The step in use, for provenance and checkpoints.
    resolved["dt"] = scene.dt;
  }

  // Engines.
  Dispatcher::Where where;
  std::vector<std::string> enginePtrs;  // per built engine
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
        enginePtrs.push_back(ptr);
      }
    }
  }

  // Engines that add bodies while the scene runs: one body from each of their templates,
  // built and removed again, checks the template and shows the dispatch tables its shape
  // and material. Its random draws come from a stream of its own: the scene's stays as the
  // generators left it.
  std::vector<Dispatcher::Planned> planned;
  {
    const std::uint64_t version = scene.bodiesVersion;
    Rng protoRng(scene.seed);
    expr.setRng(&protoRng);
    for (std::size_t i = 0; i < scene.engines.size(); ++i) {
      const auto* src = dynamic_cast<const BodySource*>(scene.engines[i].get());
      if (src == nullptr) continue;
      BodyBuilder proto(factory, scene, labels, protoRng);
      proto.setShapeNames(&shapeNames);
      for (const auto& t : src->bodyTemplates()) {
        if (t.body == nullptr) continue;
        const BodyId id = proto.buildTemplate(*t.body, enginePtrs[i] + t.pointer, Vector3r::Zero(), t.variables);
        if (id < 0) continue;
        const auto k = static_cast<std::size_t>(id);
        planned.push_back({scene.bodies.shapeType[k], scene.bodies.material[k], !scene.bodies.isFixed(id)});
        proto.retractLast();
      }
    }
    expr.setRng(&rng);
    scene.bodiesVersion = version;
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
    if (auto run = factory.validateObject(SceneSchema::run(), *v, "/run")) {
      const json& r = run->values();
      if (!r["iterations"].is_null()) sim->limit.iterations = r["iterations"].get<long long>();
      if (!r["time"].is_null()) sim->limit.time = r["time"].get<Real>();
    }
  }
  if (auto v = doc.find("stages"); v != doc.end()) StageParser(registry_, factory).parse(*v, "/stages", *sim);

  diag.throwIfAny();

  // Dispatch tables: from the functors the scene lists, else from the registry.
  Dispatcher::Functors listed;
  listed.bound = factory.builtOfKind(Kind::BoundFunctor);
  listed.geom = factory.builtOfKind(Kind::GeomFunctor);
  listed.phys = factory.builtOfKind(Kind::PhysFunctor);
  listed.law = factory.builtOfKind(Kind::LawFunctor);
  sim->dispatcher.build(registry_, factory, scene, std::move(listed), where, planned);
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
  // Run lengths in simulated time become step counts: they must fit the step counter.
  auto checkSteps = [&](double time, const std::string& ptr) {
    if (time < 0 || RunLimit::stepsIn(time, scene.dt) >= 0) return;
    diag.error(ptr, "'time' = " + shortNumber(time) + " s is " + shortNumber(time / scene.dt) + " steps of dt = " +
                        shortNumber(scene.dt) + " s, more than a run can count (at most 9223372036854775807 steps)");
  };
  checkSteps(sim->limit.time, "/run/time");
  for (std::size_t i = 0; i < sim->stages.size(); ++i)
    checkSteps(sim->stages[i].time, "/stages/" + std::to_string(i) + "/until/time");
  diag.throwIfAny();
  if (critical().limited() && scene.dt > critical().dt) {
    log::warn(fileName + ": /dt: the time step " + shortNumber(scene.dt) + " s exceeds the critical time step " +
              shortNumber(critical().dt) + " s (" + critical().how +
              "); the run may blow up: use a smaller dt, or \"dt\": {\"auto\": 0.3}");
  }
  sim->insertion = std::make_unique<RuntimeInsertion>(registry_, scene, expr, labels);
  scene.insertion = sim->insertion.get();
  resolved["seed"] = scene.seed;
  resolved["dimension"] = scene.dimension;
  sim->resolved = std::move(resolved);
  return sim;
}

}  // namespace sudodem

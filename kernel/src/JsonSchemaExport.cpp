// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/JsonSchemaExport.hpp"

#include <sstream>

#include "sudodem/kernel/SceneSchema.hpp"

namespace sudodem {

using nlohmann::json;

namespace {

json paramSchema(const ParamSpec& p) {
  json s;
  switch (p.type) {
    case ParamType::Float:
    case ParamType::Int: {
      json num = {{"type", p.type == ParamType::Int ? "integer" : "number"}};
      if (p.min) num[p.minExclusive ? "exclusiveMinimum" : "minimum"] = *p.min;
      if (p.max) num["maximum"] = *p.max;
      s = {{"anyOf", json::array({num, json{{"type", "string"}, {"description", "expression"}}})}};
      break;
    }
    case ParamType::Bool:
      s = {{"type", "boolean"}};
      break;
    case ParamType::String:
      s = {{"type", "string"}};
      if (!p.choices.empty()) s["enum"] = p.choices;
      break;
    case ParamType::Vector3:
    case ParamType::Vector2:
    case ParamType::Quaternion: {
      const int n = p.type == ParamType::Vector3 ? 3 : (p.type == ParamType::Vector2 ? 2 : 4);
      s = {{"type", "array"}, {"items", numberOrExpressionSchema()}, {"minItems", n == 3 ? 2 : n}, {"maxItems", n}};
      break;
    }
    case ParamType::StringList:
      s = {{"type", "array"}, {"items", {{"type", "string"}}}};
      break;
    case ParamType::Json:
      s = json::object();
      break;
    case ParamType::Component:
      s = {{"$ref", std::string("#/$defs/kind.") + kindName(p.componentKind)}};
      break;
    case ParamType::ComponentList:
      s = {{"type", "array"}, {"items", {{"$ref", std::string("#/$defs/kind.") + kindName(p.componentKind)}}}};
      break;
  }
  std::string doc = p.doc;
  if (!p.units.empty()) doc += " [" + p.units + "]";
  if (p.ignored) doc = "IGNORED (accepted for SudoDEM compatibility, no effect): " + doc;
  s["description"] = doc;
  if (p.ignored) s["deprecated"] = true;
  if (!p.defaultValue.is_null()) s["default"] = p.defaultValue;
  return s;
}

/// A scene object's keys, from the same SceneSchema the loader validates them with.
json objectSchema(const SceneSchema& o) {
  json props = json::object();
  json required = json::array();
  for (const auto& p : o.schema.params()) {
    json s;
    if (auto j = o.jsonSchema.find(p.name); j != o.jsonSchema.end()) {
      s = j->second;
      s["description"] = p.doc + (p.units.empty() ? "" : " [" + p.units + "]");
      if (!p.defaultValue.is_null()) s["default"] = p.defaultValue;
    } else if (auto n = o.nested.find(p.name); n != o.nested.end()) {
      s = {{"$ref", "#/$defs/scene." + n->second.schema->name}, {"description", p.doc}};
    } else {
      s = paramSchema(p);
    }
    props[p.name] = s;
    if (p.required) required.push_back(p.name);
  }
  json out = {{"type", "object"}, {"properties", props}, {"additionalProperties", false}};
  if (!required.empty()) out["required"] = required;
  if (!o.oneOf.empty()) {
    json alternatives = json::array();
    for (const auto& k : o.oneOf) alternatives.push_back(json{{"required", json::array({k})}});
    out["oneOf"] = alternatives;
  }
  if (o.nonEmpty) out["minProperties"] = 1;
  return out;
}

}  // namespace

json sceneJsonSchema(const Registry& reg) {
  json defs = json::object();
  std::map<Kind, json> byKind;
  json generators = json::array();
  for (const auto& [name, t] : reg.all()) {
    json props = json::object();
    json required = json::array();
    // A generator entry of `bodies` names its type under 'generate' and holds a template.
    const bool generator = t.kind == Kind::Generator;
    if (generator) {
      props["generate"] = {{"const", name}};
      props["body"] = {{"$ref", "#/$defs/scene.bodyTemplate"}};
      required = json::array({"generate", "body"});
    } else {
      props["type"] = {{"const", name}};
      required.push_back("type");
    }
    for (const auto& p : t.schema.params()) {
      props[p.name] = paramSchema(p);
      if (p.required) required.push_back(p.name);
    }
    json def = {{"type", "object"},
                {"description", t.doc + " (plugin " + t.plugin + ")"},
                {"properties", props},
                {"required", required},
                {"additionalProperties", false}};
    if (generator) {
      generators.push_back(def);
      continue;
    }
    defs[name] = def;
    byKind[t.kind].push_back(json{{"$ref", "#/$defs/" + name}});
  }
  for (auto& [k, refs] : byKind) {
    json names = json::array();
    for (const auto& r : refs) names.push_back(r["$ref"].get<std::string>().substr(8));
    defs[std::string("kind.") + kindName(k)] = {{"anyOf", json::array({json{{"oneOf", refs}}, json{{"enum", names}}})}};
  }
  // A kind no plugin provides still has a definition, so that references to it resolve.
  for (Kind k : {Kind::Shape, Kind::Material, Kind::BoundFunctor, Kind::GeomFunctor, Kind::PhysFunctor,
                 Kind::LawFunctor, Kind::Engine, Kind::Generator, Kind::Action}) {
    const std::string key = std::string("kind.") + kindName(k);
    if (!defs.contains(key)) defs[key] = json::object();
  }
  defs["generate"] = generators.empty() ? json(false) : json{{"oneOf", generators}};
  for (const SceneSchema* o : SceneSchema::all()) defs["scene." + o->name] = objectSchema(*o);

  json schema = objectSchema(SceneSchema::scene());
  schema["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  schema["title"] = "SudoDEM-NG scene";
  schema["$defs"] = defs;
  return schema;
}

std::string describeType(const TypeInfo& t) {
  std::ostringstream o;
  o << t.name << " (" << kindName(t.kind) << ", plugin " << t.plugin << ")\n  " << t.doc << "\n";
  if (!t.dispatchTypes.empty()) {
    o << "  dispatch: ";
    for (std::size_t i = 0; i < t.dispatchTypes.size(); ++i) o << (i ? ", " : "") << t.dispatchTypes[i];
    if (!t.produces.empty()) o << " -> " << t.produces;
    o << "\n";
  }
  if (!t.bases.empty()) {
    o << "  stands in for: ";
    for (std::size_t i = 0; i < t.bases.size(); ++i) o << (i ? ", " : "") << t.bases[i];
    o << "\n";
  }
  o << "parameters:\n";
  for (const auto& p : t.schema.params()) {
    o << "  " << p.name << " (" << paramTypeName(p.type);
    if (!p.units.empty()) o << ", " << p.units;
    o << ")";
    if (p.required)
      o << " required";
    else if (!p.defaultValue.is_null())
      o << " = " << p.defaultValue.dump();
    if (p.min || p.max) {
      auto num = [](double v) {
        std::ostringstream s;
        s << v;
        return s.str();
      };
      o << " in " << (p.min ? (p.minExclusive ? "(" : "[") : "(") << (p.min ? num(*p.min) : "-inf") << ", "
        << (p.max ? num(*p.max) : "inf") << (p.max ? "]" : ")");
    }
    if (!p.choices.empty()) {
      o << " one of:";
      for (const auto& c : p.choices) o << " " << c;
    }
    if (p.ignored) o << " IGNORED (accepted for SudoDEM compatibility, no effect)";
    o << "\n      " << p.doc << "\n";
  }
  if (!t.attributes.empty()) {
    o << "attributes (read-only, '<label>.<name>' in a Recorder; numeric parameters too):\n";
    for (const auto& [name, doc] : t.attributes) o << "  " << name << "\n      " << doc << "\n";
  }
  return o.str();
}

}  // namespace sudodem

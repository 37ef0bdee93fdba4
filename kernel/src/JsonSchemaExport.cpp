// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/JsonSchemaExport.hpp"

#include <sstream>

namespace sudodem {

using nlohmann::json;

namespace {

json numberOrExpression() {
  return json{
      {"anyOf", json::array({json{{"type", "number"}}, json{{"type", "string"}, {"description", "expression"}}})}};
}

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
      s = {{"type", "array"}, {"items", numberOrExpression()}, {"minItems", n == 3 ? 2 : n}, {"maxItems", n}};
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
  s["description"] = doc;
  if (!p.defaultValue.is_null()) s["default"] = p.defaultValue;
  return s;
}

}  // namespace

json sceneJsonSchema(const Registry& reg) {
  json defs = json::object();
  std::map<Kind, json> byKind;
  for (const auto& [name, t] : reg.all()) {
    json props = json::object();
    props["type"] = {{"const", name}};
    json required = json::array({"type"});
    for (const auto& p : t.schema.params()) {
      props[p.name] = paramSchema(p);
      if (p.required) required.push_back(p.name);
    }
    defs[name] = {{"type", "object"},
                  {"description", t.doc + " (plugin " + t.plugin + ")"},
                  {"properties", props},
                  {"required", required},
                  {"additionalProperties", false}};
    byKind[t.kind].push_back(json{{"$ref", "#/$defs/" + name}});
  }
  for (auto& [k, refs] : byKind) {
    json names = json::array();
    for (const auto& r : refs) names.push_back(r["$ref"].get<std::string>().substr(8));
    defs[std::string("kind.") + kindName(k)] = {{"anyOf", json::array({json{{"oneOf", refs}}, json{{"enum", names}}})}};
  }
  json vec = {{"type", "array"}, {"items", numberOrExpression()}, {"minItems", 2}, {"maxItems", 3}};
  json body = {{"type", "object"},
               {"properties",
                {{"shape", {{"$ref", "#/$defs/kind.Shape"}}},
                 {"material", {{"anyOf", json::array({json{{"type", "string"}}, json{{"type", "integer"}}})}}},
                 {"pos", vec},
                 {"ori",
                  {{"anyOf", json::array({json{{"type", "array"}, {"minItems", 4}, {"maxItems", 4}},
                                          json{{"const", "randomOrientation()"}}})}}},
                 {"vel", vec},
                 {"angVel", vec},
                 {"fixed", {{"type", "boolean"}}},
                 {"blockedDOFs", {{"type", "string"}, {"pattern", "^[xyzXYZ]*$"}}},
                 {"color", vec},
                 {"label", {{"type", "string"}}}}},
               {"additionalProperties", false}};
  defs["body"] = body;
  json schema = {
      {"$schema", "https://json-schema.org/draft/2020-12/schema"},
      {"title", "SudoDEM-NG scene"},
      {"type", "object"},
      {"required", json::array({"sudodem", "dt"})},
      {"oneOf", json::array({json{{"required", json::array({"run"})}}, json{{"required", json::array({"stages"})}}})},
      {"additionalProperties", false},
      {"properties",
       {{"sudodem", {{"const", 1}, {"description", "scene format version"}}},
        {"description", {{"type", "string"}}},
        {"dimension", {{"enum", json::array({2, 3})}, {"default", 3}}},
        {"seed", {{"type", "integer"}, {"minimum", 0}, {"default", 0}}},
        {"variables", {{"type", "object"}, {"additionalProperties", numberOrExpression()}}},
        {"plugins", {{"type", "array"}, {"items", {{"type", "string"}}}}},
        {"dt", numberOrExpression()},
        {"materials", {{"type", "array"}, {"items", {{"$ref", "#/$defs/kind.Material"}}}}},
        {"bodies", {{"type", "array"}, {"items", {{"type", "object"}}}}},
        {"engines", {{"type", "array"}, {"items", {{"$ref", "#/$defs/kind.Engine"}}}}},
        {"run", {{"type", "object"}}},
        {"start",
         {{"type", "object"},
          {"required", json::array({"checkpoint"})},
          {"additionalProperties", false},
          {"properties",
           {{"checkpoint", {{"type", "string"}, {"description", "checkpoint file (.sdck) to start from"}}}}}}},
        {"stages",
         {{"type", "array"},
          {"minItems", 1},
          {"items",
           {{"type", "object"},
            {"required", json::array({"until"})},
            {"additionalProperties", false},
            {"properties",
             {{"label", {{"type", "string"}}},
              {"description", {{"type", "string"}}},
              {"set", {{"type", "object"}, {"description", "\"<engine label>.<parameter>\": value"}}},
              {"actions", {{"type", "array"}, {"items", {{"$ref", "#/$defs/kind.Action"}}}}},
              {"until",
               {{"type", "object"},
                {"minProperties", 1},
                {"additionalProperties", false},
                {"properties",
                 {{"iterations", numberOrExpression()},
                  {"time", numberOrExpression()},
                  {"event",
                   {{"anyOf", json::array({json{{"type", "string"}},
                                           json{{"type", "array"}, {"items", {{"type", "string"}}}}})}}}}}}}}}}}}}}},
      {"$defs", defs}};
  if (!defs.contains("kind.Action")) schema["$defs"]["kind.Action"] = json::object();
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
    o << "\n      " << p.doc << "\n";
  }
  return o.str();
}

}  // namespace sudodem

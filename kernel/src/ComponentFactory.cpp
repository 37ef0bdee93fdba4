// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/ComponentFactory.hpp"

#include <climits>
#include <cmath>
#include <sstream>

#include "sudodem/Log.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/Shape.hpp"
#include "sudodem/Suggest.hpp"

namespace sudodem {

using nlohmann::json;

std::string jsonTypeName(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    case json::value_t::string:
      return "a string";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return "an integer";
    case json::value_t::number_float:
      return "a number";
    default:
      return "a value";
  }
}

static std::string withArticle(const std::string& noun) {
  const bool vowel = !noun.empty() && std::string("AEIOUaeiou").find(noun[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + noun;
}

static std::string fmtNumber(double v) {
  if (std::isnan(v)) return "NaN";
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

const std::vector<std::shared_ptr<Component>>& ComponentFactory::builtOfKind(Kind k) const {
  static const std::vector<std::shared_ptr<Component>> none;
  auto it = built_.find(k);
  return it == built_.end() ? none : it->second;
}

std::optional<double> ComponentFactory::number(const json& v, const std::string& ptr, const std::string& what) {
  double x = 0;
  if (v.is_number()) {
    x = v.get<double>();
  } else if (v.is_string()) {
    try {
      x = expr_.evaluate(v.get<std::string>());
    } catch (const ExpressionError& e) {
      diag_.error(ptr, e.what());
      return std::nullopt;
    }
  } else {
    diag_.error(ptr, what + " must be a number or an expression string, not " + jsonTypeName(v));
    return std::nullopt;
  }
  if (!std::isfinite(x)) {
    diag_.error(ptr, what + " is not a finite number (" + fmtNumber(x) + ")");
    return std::nullopt;
  }
  return x;
}

std::optional<long long> ComponentFactory::integer(const json& v, const std::string& ptr, const std::string& what) {
  const std::string range = " is beyond the range of a 64-bit integer (at most 9223372036854775807 in magnitude)";
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(LLONG_MAX)) {
    diag_.error(ptr, what + range + ": " + v.dump());
    return std::nullopt;
  }
  if (v.is_number_integer() || v.is_number_unsigned()) return v.get<long long>();
  auto x = number(v, ptr, what);
  if (!x) return std::nullopt;
  if (std::floor(*x) != *x) {
    diag_.error(ptr, what + " must be a whole number, not " + fmtNumber(*x));
    return std::nullopt;
  }
  // Every double this large is whole (1e18 is); 2^63 and beyond do not fit.
  if (!(std::abs(*x) < 9223372036854775808.0)) {
    diag_.error(ptr, what + range + ": " + fmtNumber(*x));
    return std::nullopt;
  }
  return static_cast<long long>(*x);
}

std::optional<std::vector<double>> ComponentFactory::numbers(const json& v, const std::string& ptr, std::size_t n,
                                                             const std::string& what) {
  if (!v.is_array() || v.size() != n) {
    diag_.error(ptr, what + " must be an array of " + std::to_string(n) + " numbers, not " +
                         (v.is_array() ? "an array of " + std::to_string(v.size()) : jsonTypeName(v)));
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (std::size_t i = 0; i < n; ++i) {
    auto x = number(v[i], ptr + "/" + std::to_string(i), what + "[" + std::to_string(i) + "]");
    if (x)
      out.push_back(*x);
    else
      ok = false;
  }
  if (!ok) return std::nullopt;
  return out;
}

namespace {

// A value inside the parameter's range, for a parameter that has no default: the shapes
// are built only to ask them which dimension they fit, never used.
json standIn(const ParamSpec& p) {
  auto inRange = [&p](double x) {
    if (p.min && (p.minExclusive ? x <= *p.min : x < *p.min)) x = *p.min + 1;
    if (p.max && x > *p.max) x = *p.max;
    return x;
  };
  switch (p.type) {
    case ParamType::Float:
      return inRange(1.0);
    case ParamType::Int:
      return static_cast<long long>(std::floor(inRange(1.0)));
    case ParamType::Bool:
      return false;
    case ParamType::String:
      return p.choices.empty() ? std::string() : p.choices.front();
    case ParamType::Vector3:
      return json::array({1.0, 1.0, 1.0});
    case ParamType::Vector2:
      return json::array({1.0, 1.0});
    case ParamType::Quaternion:
      return json::array({1.0, 0.0, 0.0, 0.0});
    case ParamType::StringList:
    case ParamType::ComponentList:
      return json::array();
    default:
      return json();
  }
}

bool isZero(const json& v) {
  if (v.is_number()) return v.get<double>() == 0;
  if (!v.is_array() || v.empty()) return false;
  for (const auto& x : v) {
    if (!x.is_number() || x.get<double>() != 0) return false;
  }
  return true;
}

}  // namespace

std::vector<std::string> ComponentFactory::shapesFitting(int dimension) {
  // Free-form values without a default are most often lists of sizes ([rx+, rx-, ...]):
  // arrays of ones of the usual lengths are tried for them.
  auto ones = [](std::size_t n) { return json(std::vector<double>(n, 1.0)); };
  const std::vector<json> freeFormGuesses = {json(), ones(6), ones(3), ones(2), ones(4), ones(1), json(1.0)};
  std::vector<std::string> names;
  for (const TypeInfo* t : registry_.ofKind(Kind::Shape)) {
    auto it = fits_.find(t->name);
    if (it == fits_.end()) {
      std::optional<std::pair<bool, bool>> fit;
      bool buildable = true, freeForm = false;
      for (const auto& p : t->schema.params()) {
        if (p.type == ParamType::Component) buildable = false;
        if (p.type == ParamType::Json && (p.required || p.defaultValue.is_null())) freeForm = true;
      }
      // With the defaults first; then with zero sizes (the defaults of required extents)
      // replaced too, for shapes whose configure() refuses a zero size.
      for (int zeros = 0; zeros < 2 && buildable && !fit; ++zeros) {
        for (std::size_t g = 0; g < freeFormGuesses.size() && !fit && (g == 0 || freeForm); ++g) {
          json v = json::object();
          for (const auto& p : t->schema.params()) {
            const bool missing = p.required || p.defaultValue.is_null();
            if (missing && p.type == ParamType::Json)
              v[p.name] = freeFormGuesses[g];
            else
              v[p.name] = missing || (zeros == 1 && isZero(p.defaultValue)) ? standIn(p) : p.defaultValue;
          }
          try {
            auto s = std::dynamic_pointer_cast<Shape>(t->factory(Params(v)));
            if (s) fit = std::make_pair(s->fitsDimension(2), s->fitsDimension(3));
          } catch (const std::exception&) {
            // Not buildable from these values; a type no try builds is left out of the list.
          }
        }
      }
      it = fits_.emplace(t->name, fit).first;
    }
    if (it->second && (dimension == 2 ? it->second->first : it->second->second)) names.push_back(t->name);
  }
  return names;
}

const TypeInfo* ComponentFactory::lookup(Kind kind, const std::string& name, const std::string& ptr) {
  const TypeInfo* t = registry_.find(name);
  if (t == nullptr) {
    if (const std::string* why = SceneSchema::reservedType(name)) {
      diag_.error(ptr, "'" + name + "': " + *why);
      return nullptr;
    }
    const std::string k = kindName(kind);
    diag_.error(ptr, unknownNameMessage("unknown " + k + " type", name, "", registry_.namesOfKind(kind), "registered",
                                        "(no " + k + " types are registered: is the plugin path right?)"));
    return nullptr;
  }
  if (t->kind != kind) {
    diag_.error(ptr, "'" + name + "' is " + withArticle(kindName(t->kind)) + " (from plugin '" + t->plugin +
                         "'), but " + withArticle(kindName(kind)) + " is expected here");
    return nullptr;
  }
  return t;
}

std::optional<json> ComponentFactory::checkValue(const ParamSpec& spec, const json& v, const std::string& ptr,
                                                 Params& params) {
  const std::string what = "'" + spec.name + "'";
  auto checkRange = [&](double x) -> bool {
    if (spec.min && (spec.minExclusive ? x <= *spec.min : x < *spec.min)) {
      diag_.error(ptr, what + " must be " + (spec.minExclusive ? "> " : ">= ") + fmtNumber(*spec.min) + ", not " +
                           fmtNumber(x));
      return false;
    }
    if (spec.max && x > *spec.max) {
      diag_.error(ptr, what + " must be <= " + fmtNumber(*spec.max) + ", not " + fmtNumber(x));
      return false;
    }
    return true;
  };
  switch (spec.type) {
    case ParamType::Float: {
      auto x = number(v, ptr, what);
      if (!x || !checkRange(*x)) return std::nullopt;
      return json(*x);
    }
    case ParamType::Int: {
      if (v.is_boolean()) {
        diag_.error(ptr, what + " must be an integer, not a boolean");
        return std::nullopt;
      }
      auto x = integer(v, ptr, what);
      if (!x || !checkRange(static_cast<double>(*x))) return std::nullopt;
      return json(*x);
    }
    case ParamType::Bool:
      if (!v.is_boolean()) {
        diag_.error(ptr, what + " must be true or false, not " + jsonTypeName(v));
        return std::nullopt;
      }
      return v;
    case ParamType::String: {
      if (!v.is_string()) {
        diag_.error(ptr, what + " must be a string, not " + jsonTypeName(v));
        return std::nullopt;
      }
      const auto s = v.get<std::string>();
      if (!spec.choices.empty() && std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end()) {
        std::string msg =
            what + " must be one of " + joinNames(spec.choices) + ", not '" + s + "';" + didYouMean(s, spec.choices);
        if (msg.back() == ';') msg.pop_back();
        diag_.error(ptr, msg);
        return std::nullopt;
      }
      return v;
    }
    case ParamType::Vector3: {
      json in = v;
      if (dimension_ == 2 && v.is_array() && v.size() == 2) in.push_back(0.0);
      auto xs = numbers(in, ptr, 3, what);
      if (!xs) return std::nullopt;
      return json(*xs);
    }
    case ParamType::Vector2: {
      auto xs = numbers(v, ptr, 2, what);
      if (!xs) return std::nullopt;
      return json(*xs);
    }
    case ParamType::Quaternion: {
      auto xs = numbers(v, ptr, 4, what);
      if (!xs) return std::nullopt;
      const double n = std::sqrt((*xs)[0] * (*xs)[0] + (*xs)[1] * (*xs)[1] + (*xs)[2] * (*xs)[2] + (*xs)[3] * (*xs)[3]);
      if (n == 0) {
        diag_.error(ptr, what + " is a zero quaternion");
        return std::nullopt;
      }
      for (auto& x : *xs) x /= n;
      return json(*xs);
    }
    case ParamType::StringList: {
      if (!v.is_array()) {
        diag_.error(ptr, what + " must be an array of strings, not " + jsonTypeName(v));
        return std::nullopt;
      }
      bool ok = true;
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (!v[i].is_string()) {
          diag_.error(ptr + "/" + std::to_string(i),
                      "items of " + what + " must be strings, not " + jsonTypeName(v[i]));
          ok = false;
        }
      }
      if (!ok) return std::nullopt;
      return v;
    }
    case ParamType::Json:
      return v;
    case ParamType::Component: {
      json filled;
      auto c = build(spec.componentKind, v, ptr, &filled);
      if (!c) return std::nullopt;
      params.setComponents(spec.name, {c});
      return filled;
    }
    case ParamType::ComponentList: {
      if (!v.is_array()) {
        diag_.error(ptr, what + " must be an array of components, not " + jsonTypeName(v));
        return std::nullopt;
      }
      std::vector<std::shared_ptr<Component>> list;
      json filledList = json::array();
      bool ok = true;
      for (std::size_t i = 0; i < v.size(); ++i) {
        json filled;
        auto c = build(spec.componentKind, v[i], ptr + "/" + std::to_string(i), &filled);
        if (c) {
          list.push_back(c);
          filledList.push_back(filled);
        } else {
          ok = false;
        }
      }
      if (!ok) return std::nullopt;
      params.setComponents(spec.name, std::move(list));
      return filledList;
    }
  }
  return std::nullopt;
}

std::optional<json> ComponentFactory::value(const ParamSpec& spec, const json& v, const std::string& ptr) {
  Params unused;
  return checkValue(spec, v, ptr, unused);
}

std::optional<Params> ComponentFactory::checkObject(const Schema& schema, const Wording& wording, const json& obj,
                                                    const std::string& ptr, const std::set<std::string>& extraKeys,
                                                    const std::map<std::string, Check>& checks,
                                                    const std::set<std::string>& deferred, const SceneSchema* scene) {
  Params params;
  bool ok = true;
  std::vector<std::string> valid;
  for (const auto& p : schema.params()) valid.push_back(p.name);
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string& key = it.key();
    if ((scene == nullptr && key == "type") || extraKeys.count(key)) continue;
    if (schema.find(key) == nullptr) {
      // A key kept for a feature still to come says so instead of "unknown".
      const std::string* why = nullptr;
      if (scene != nullptr) {
        if (auto r = scene->reserved.find(key); r != scene->reserved.end()) why = &r->second;
      }
      diag_.error(
          ptr + "/" + pointerEscape(key),
          why != nullptr ? "'" + key + "': " + *why : unknownNameMessage(wording.unknown, key, wording.context, valid));
      ok = false;
    }
  }
  for (const auto& spec : schema.params()) {
    const std::string p = ptr + "/" + pointerEscape(spec.name);
    auto it = obj.find(spec.name);
    const bool present = it != obj.end();
    if (!present && (spec.required || spec.defaultValue.is_null())) {
      if (!spec.required && (spec.type == ParamType::Json || wording.nullDefaultIsOptional)) {
        params.values()[spec.name] = nullptr;
        continue;
      }
      std::string why = spec.doc;
      if (!spec.units.empty()) why += " in " + spec.units;
      if (spec.type == ParamType::Component || spec.type == ParamType::ComponentList)
        why += "; registered: " + joinNames(registry_.namesOfKind(spec.componentKind));
      diag_.error(ptr, wording.missing + " '" + spec.name + "'" + wording.context + " (" + why + ")");
      ok = false;
      continue;
    }
    if (deferred.count(spec.name)) continue;
    if (present && spec.ignored) {
      // Accepted so that SudoDEM scenes load, but the user should know it does nothing.
      log::warn((diag_.file().empty() ? std::string() : diag_.file() + ": ") + p + ": '" + spec.name + "'" +
                wording.context + " is accepted for SudoDEM compatibility and has no effect here (" + spec.doc + ")");
    }
    const json& v = present ? *it : spec.defaultValue;
    std::optional<json> checked;
    const SceneSchema::Nested* nested = nullptr;
    if (scene != nullptr) {
      if (auto n = scene->nested.find(spec.name); n != scene->nested.end()) nested = &n->second;
    }
    if (auto c = checks.find(spec.name); c != checks.end()) {
      checked = c->second(v, p);
    } else if (nested != nullptr) {
      auto inner = validateObject(*nested->schema, v, p);
      if (inner) checked = inner->values();
    } else {
      checked = checkValue(spec, v, p, params);
    }
    // A refused default (a plugin's, or one an expression default evaluates to) is reported
    // like a refused value: the component must not be built without the key.
    if (checked)
      params.values()[spec.name] = *checked;
    else
      ok = false;
  }
  if (!ok) return std::nullopt;
  return params;
}

std::optional<Params> ComponentFactory::validate(const TypeInfo& type, const json& obj, const std::string& ptr,
                                                 const std::set<std::string>& extraKeys) {
  const Wording w{"unknown parameter", " of " + type.name, "missing required parameter", false};
  return checkObject(type.schema, w, obj, ptr, extraKeys, {}, {}, nullptr);
}

std::optional<Params> ComponentFactory::validateObject(const SceneSchema& schema, const json& obj,
                                                       const std::string& ptr,
                                                       const std::map<std::string, Check>& checks,
                                                       const std::set<std::string>& deferred) {
  if (!obj.is_object()) {
    diag_.error(ptr, schema.what + " must be " + schema.expectedShape() + ", not " + jsonTypeName(obj));
    return std::nullopt;
  }
  const std::size_t before = diag_.problems().size();
  const Wording w{"unknown " + schema.keyWord, "", "missing required key", true};
  auto params = checkObject(schema.schema, w, obj, ptr, {}, checks, deferred, &schema);
  auto quoted = [](const std::vector<std::string>& names, const std::string& sep) {
    std::string s;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (i != 0) s += i + 1 == names.size() ? sep : ", ";
      s += "'" + names[i] + "'";
    }
    return s;
  };
  if (!schema.oneOf.empty()) {
    std::vector<std::string> present;
    for (const auto& k : schema.oneOf) {
      if (obj.contains(k)) present.push_back(k);
    }
    const std::string doc = schema.oneOfDoc.empty() ? "" : " (" + schema.oneOfDoc + ")";
    if (present.empty())
      diag_.error(ptr, "missing key " + quoted(schema.oneOf, " or ") + doc);
    else if (present.size() > 1)
      diag_.error(ptr + "/" + pointerEscape(present[0]), "either " + quoted(schema.oneOf, " or ") + ", not " +
                                                             (present.size() == 2 ? "both" : "several") + doc);
  }
  if (schema.nonEmpty && obj.empty())
    diag_.error(ptr, schema.what + " needs at least one of " + quoted(schema.keys(), " or "));
  if (diag_.problems().size() != before) return std::nullopt;
  return params;
}

std::shared_ptr<Component> ComponentFactory::build(Kind kind, const json& spec, const std::string& ptr, json* filled) {
  json obj;
  if (spec.is_string()) {
    obj = json{{"type", spec}};
  } else if (spec.is_object()) {
    obj = spec;
  } else {
    diag_.error(ptr, "expected " + withArticle(kindName(kind)) + " ({\"type\": \"...\", ...} or a type name), not " +
                         jsonTypeName(spec));
    return nullptr;
  }
  auto t = obj.find("type");
  if (t == obj.end()) {
    auto names = registry_.namesOfKind(kind);
    diag_.error(ptr, std::string("missing required key 'type' (the ") + kindName(kind) +
                         " type; registered: " + joinNames(names) + ")");
    return nullptr;
  }
  if (!t->is_string()) {
    diag_.error(ptr + "/type", "'type' must be a string, not " + jsonTypeName(*t));
    return nullptr;
  }
  const TypeInfo* type = lookup(kind, t->get<std::string>(), ptr + "/type");
  if (type == nullptr) return nullptr;
  auto params = validate(*type, obj, ptr);
  if (!params) return nullptr;
  std::shared_ptr<Component> c;
  try {
    c = type->factory(*params);
  } catch (const std::exception& e) {
    // The one mapping of exceptions to problems (InputError, ParamError, invalid_argument).
    if (!reportException(diag_, ptr, type->name, e)) throw;
    return nullptr;
  }
  c->typeName = type->name;
  c->parameters = params->values();
  c->parameters["type"] = type->name;
  if (filled != nullptr) *filled = c->parameters;
  built_[kind].push_back(c);
  return c;
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace sudodem {

/// What a component is; a scene key names the kind it expects ("shape", "engines", ...).
enum class Kind { Shape, Material, BoundFunctor, GeomFunctor, PhysFunctor, LawFunctor, Engine, Generator, Action };

const char* kindName(Kind k);

enum class ParamType {
  Float,  ///< real number or expression string
  Int,    ///< integer or expression string that evaluates to a whole number
  Bool,
  String,
  Vector3,  ///< three numbers/expressions (two in a 2D scene are padded with 0)
  Vector2,
  Quaternion,  ///< w, x, y, z
  StringList,
  Json,       ///< free-form; the component validates it itself
  Component,  ///< one component of kind `componentKind` ({"type": ...} or a type name)
  ComponentList
};

const char* paramTypeName(ParamType t);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Float;
  std::string doc;
  nlohmann::json defaultValue;  ///< null means "required"
  bool required = false;
  std::optional<double> min, max;  ///< inclusive bounds for Real/Int
  bool minExclusive = false;
  std::vector<std::string> choices;   ///< for String: the allowed values
  std::string units;                  ///< SI unit, e.g. "N/m"; empty for dimensionless
  Kind componentKind = Kind::Engine;  ///< for Component/ComponentList
  /// A SudoDEM parameter accepted for compatibility that has no effect here.
  bool ignored = false;
};

/// The parameter schema of a component, built by its Declaration (sudodem/Declaration.hpp)
/// with a fluent interface: d.real("damping", &T::damping, 0.2, "...").range(0, 1);
class Schema {
 public:
  class Builder {
   public:
    Builder(Schema& s, std::size_t i) : s_(s), i_(i) {}
    Builder& range(double lo, double hi) {
      spec().min = lo;
      spec().max = hi;
      return *this;
    }
    Builder& min(double lo, bool exclusive = false) {
      spec().min = lo;
      spec().minExclusive = exclusive;
      return *this;
    }
    Builder& max(double hi) {
      spec().max = hi;
      return *this;
    }
    Builder& units(std::string u) {
      spec().units = std::move(u);
      return *this;
    }
    Builder& choices(std::vector<std::string> c) {
      spec().choices = std::move(c);
      return *this;
    }
    Builder& required() {
      spec().required = true;
      spec().defaultValue = nullptr;
      return *this;
    }
    Builder& kind(Kind k) {
      spec().componentKind = k;
      return *this;
    }
    Builder& ignored() {
      spec().ignored = true;
      return *this;
    }

   private:
    ParamSpec& spec() { return s_.params_[i_]; }
    Schema& s_;
    std::size_t i_;
  };

  Builder add(std::string name, ParamType type, nlohmann::json def, std::string doc) {
    ParamSpec p;
    p.name = std::move(name);
    p.type = type;
    p.doc = std::move(doc);
    p.defaultValue = std::move(def);
    params_.push_back(std::move(p));
    return Builder(*this, params_.size() - 1);
  }
  Builder real(std::string n, double def, std::string doc) {
    return add(std::move(n), ParamType::Float, def, std::move(doc));
  }
  Builder integer(std::string n, long long def, std::string doc) {
    return add(std::move(n), ParamType::Int, def, std::move(doc));
  }
  Builder boolean(std::string n, bool def, std::string doc) {
    return add(std::move(n), ParamType::Bool, def, std::move(doc));
  }
  Builder string(std::string n, std::string def, std::string doc) {
    return add(std::move(n), ParamType::String, std::move(def), std::move(doc));
  }
  Builder vector3(std::string n, std::array<double, 3> def, std::string doc) {
    return add(std::move(n), ParamType::Vector3, nlohmann::json(def), std::move(doc));
  }
  Builder strings(std::string n, std::vector<std::string> def, std::string doc) {
    return add(std::move(n), ParamType::StringList, nlohmann::json(def), std::move(doc));
  }
  Builder json(std::string n, nlohmann::json def, std::string doc) {
    return add(std::move(n), ParamType::Json, std::move(def), std::move(doc));
  }
  Builder components(std::string n, Kind k, std::string doc) {
    auto b = add(std::move(n), ParamType::ComponentList, nlohmann::json::array(), std::move(doc));
    b.kind(k);
    return b;
  }

  /// Changes the default of a parameter declared earlier (an inherited one).
  void setDefault(const std::string& name, nlohmann::json def) {
    for (auto& p : params_) {
      if (p.name == name) p.defaultValue = std::move(def);
    }
  }
  const ParamSpec* find(const std::string& name) const {
    for (const auto& p : params_) {
      if (p.name == name) return &p;
    }
    return nullptr;
  }
  const std::vector<ParamSpec>& params() const { return params_; }
  /// The same schema without component-valued parameters (a stage's `set` re-validates
  /// values only: nested components are never rebuilt while the scene runs).
  Schema withoutComponents() const {
    Schema s;
    for (const auto& p : params_) {
      if (p.type != ParamType::Component && p.type != ParamType::ComponentList) s.params_.push_back(p);
    }
    return s;
  }

 private:
  std::vector<ParamSpec> params_;
};

}  // namespace sudodem

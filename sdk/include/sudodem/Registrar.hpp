// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "sudodem/Action.hpp"
#include "sudodem/Component.hpp"
#include "sudodem/Declaration.hpp"
#include "sudodem/Engine.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/Generator.hpp"
#include "sudodem/Material.hpp"
#include "sudodem/PeriodicEngine.hpp"
#include "sudodem/Schema.hpp"
#include "sudodem/Shape.hpp"

namespace sudodem {

using Factory = std::function<std::shared_ptr<Component>(const Params&)>;

/// Everything the registry knows about a component type.
struct TypeInfo {
  Kind kind = Kind::Engine;
  std::string name;
  std::string doc;
  Schema schema;
  Factory factory;
  /// Ig2: the two shape types; Ip2: the two material types; Law: geometry and physics types.
  std::vector<std::string> dispatchTypes;
  /// Ig2: the geometry type it produces; Ip2: the physics type it produces.
  std::vector<std::string> producesLineage;
  std::string produces;
  /// Shapes and materials: the types this one may stand in for in dispatch (nearest first).
  std::vector<std::string> bases;
  /// Declared read-only attributes (name, doc).
  std::vector<std::pair<std::string, std::string>> attributes;
  std::string plugin;  ///< filled by the kernel
};

/// The kind of a component type, from the SDK base it derives from.
template <class T>
constexpr Kind kindOf() {
  if constexpr (std::is_base_of_v<Shape, T>)
    return Kind::Shape;
  else if constexpr (std::is_base_of_v<Material, T>)
    return Kind::Material;
  else if constexpr (std::is_base_of_v<BoundFunctor, T>)
    return Kind::BoundFunctor;
  else if constexpr (std::is_base_of_v<GeomFunctor, T>)
    return Kind::GeomFunctor;
  else if constexpr (std::is_base_of_v<PhysFunctor, T>)
    return Kind::PhysFunctor;
  else if constexpr (std::is_base_of_v<LawFunctor, T>)
    return Kind::LawFunctor;
  else if constexpr (std::is_base_of_v<Engine, T>)
    return Kind::Engine;
  else if constexpr (std::is_base_of_v<Generator, T>)
    return Kind::Generator;
  else {
    static_assert(std::is_base_of_v<Action, T>, "a component derives from one of the SDK's component kinds");
    return Kind::Action;
  }
}

/// The dispatch name of a shape, material, geometry or physics type, then those of the
/// types it stands in for (nearest first): T::kTypeName, then along `using Super = ...`.
template <class T>
void lineageOf(std::vector<std::string>& out) {
  out.emplace_back(T::kTypeName);
  if constexpr (requires { typename T::Super; }) {
    using S = typename T::Super;
    static_assert(std::is_base_of_v<S, T>, "Super names a base class");
    if constexpr (requires { S::kTypeName; }) {
      static_assert(std::string_view(S::kTypeName) != std::string_view(T::kTypeName),
                    "a type with `Super` declares its own kTypeName");
      lineageOf<S>(out);
    }
  }
}
template <class T>
std::vector<std::string> lineageOf() {
  std::vector<std::string> out;
  lineageOf<T>(out);
  return out;
}

/// The declaration of T's parameters: the SDK bases' parameters first, then T::declare.
template <class T>
const Declaration<T>& declarationOf() {
  static const Declaration<T> declaration = [] {
    Declaration<T> d;
    if constexpr (std::is_base_of_v<PeriodicEngine, T>)
      PeriodicEngine::declareBase(d);
    else if constexpr (std::is_base_of_v<Engine, T>)
      Engine::declareBase(d);
    if constexpr (std::is_base_of_v<Material, T>) Material::declareBase(d);
    if constexpr (requires { T::declare(d); }) T::declare(d);
    return d;
  }();
  return declaration;
}

/// Builds a T from validated parameters (every key of its schema present): members filled,
/// then configure(). The kernel's factory for T; tests may call make() below instead.
template <class T>
std::shared_ptr<T> construct(const Params& p) {
  auto c = std::make_shared<T>();
  c->declaration = &declarationOf<T>();
  declarationOf<T>().fill(*c, p);
  c->configure();
  return c;
}

/// A T from the given values and the schema's defaults, without the kernel's validation
/// (expressions are not evaluated): for tests and tools.
template <class T>
std::shared_ptr<T> make(const nlohmann::json& values = nlohmann::json::object()) {
  nlohmann::json v = nlohmann::json::object();
  for (const auto& spec : declarationOf<T>().schema().params()) v[spec.name] = spec.defaultValue;
  for (auto it = values.begin(); it != values.end(); ++it) v[it.key()] = it.value();
  return construct<T>(Params(v));
}

/// Passed to a plugin's register function; the kernel's registry stands behind it.
class Registrar {
 public:
  Registrar() = default;
  Registrar(const Registrar&) = delete;
  Registrar& operator=(const Registrar&) = delete;
  virtual ~Registrar() = default;

  virtual void add(TypeInfo info) = 0;
  /// Declares a geometry, physics or interface type and what it stands in for (nearest
  /// first), for dispatch: a law for FrictPhys also handles a physics derived from it.
  virtual void declareType(const std::string& name, std::vector<std::string> bases) = 0;

  /// Registers component type T: its kind from its SDK base, name and doc from
  /// T::kTypeName / T::kTypeDoc, the parameters from T::declare, and for functors the
  /// dispatch and produced types from the typed base (Ig2For, Ip2For, LawFor, Bo1For).
  template <class T>
  void add() {
    TypeInfo t;
    t.kind = kindOf<T>();
    t.name = T::kTypeName;
    t.doc = T::kTypeDoc;
    t.schema = declarationOf<T>().schema();
    t.attributes = declarationOf<T>().attributeDocs();
    t.factory = [](const Params& p) -> std::shared_ptr<Component> { return construct<T>(p); };
    if constexpr (kindOf<T>() == Kind::Shape || kindOf<T>() == Kind::Material) {
      auto lin = lineageOf<T>();
      declareLineage(lin);
      t.bases.assign(lin.begin() + 1, lin.end());
    } else if constexpr (kindOf<T>() == Kind::BoundFunctor) {
      t.dispatchTypes = {declared<typename T::Shape1>()};
    } else if constexpr (kindOf<T>() == Kind::GeomFunctor) {
      t.dispatchTypes = {declared<typename T::Shape1>(), declared<typename T::Shape2>()};
      t.produces = declared<typename T::Geom>();
    } else if constexpr (kindOf<T>() == Kind::PhysFunctor) {
      t.dispatchTypes = {declared<typename T::Material1>(), declared<typename T::Material2>()};
      t.produces = declared<typename T::Phys>();
    } else if constexpr (kindOf<T>() == Kind::LawFunctor) {
      t.dispatchTypes = {declared<typename T::Geom>(), declared<typename T::Phys>()};
    }
    add(std::move(t));
  }

 private:
  void declareLineage(const std::vector<std::string>& lin) {
    for (std::size_t i = 1; i < lin.size(); ++i)
      declareType(lin[i], {lin.begin() + static_cast<long>(i) + 1, lin.end()});
  }
  /// The dispatch name of T, with its lineage declared.
  template <class T>
  std::string declared() {
    auto lin = lineageOf<T>();
    declareType(lin[0], {lin.begin() + 1, lin.end()});
    declareLineage(lin);
    return lin[0];
  }
};

}  // namespace sudodem

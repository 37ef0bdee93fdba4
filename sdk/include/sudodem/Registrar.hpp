// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sudodem/Component.hpp"
#include "sudodem/Schema.hpp"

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
  std::string produces;
  /// Shapes and materials: the types this one may stand in for in dispatch (nearest first).
  std::vector<std::string> bases;
  std::string plugin;  ///< filled by the kernel
};

/// Passed to a plugin's register function; the kernel's registry stands behind it.
class Registrar {
 public:
  Registrar() = default;
  Registrar(const Registrar&) = delete;
  Registrar& operator=(const Registrar&) = delete;
  virtual ~Registrar() = default;

  virtual void add(TypeInfo info) = 0;
  /// Declares a geometry or physics type and what it derives from, for law dispatch
  /// (a law for FrictPhys also handles RolFrictPhys).
  virtual void declareType(const std::string& name, std::vector<std::string> bases) = 0;

  template <class T>
  static Factory factoryOf() {
    return [](const Params& p) -> std::shared_ptr<Component> { return std::make_shared<T>(p); };
  }

  template <class T>
  void component(Kind kind, std::string name, std::string doc, std::vector<std::string> bases = {}) {
    TypeInfo t;
    t.kind = kind;
    t.name = std::move(name);
    t.doc = std::move(doc);
    t.schema = T::schema();
    t.factory = factoryOf<T>();
    t.bases = std::move(bases);
    add(std::move(t));
  }
  template <class T>
  void geomFunctor(std::string name, std::string shape1, std::string shape2, std::string geomType, std::string doc) {
    TypeInfo t;
    t.kind = Kind::GeomFunctor;
    t.name = std::move(name);
    t.doc = std::move(doc);
    t.schema = T::schema();
    t.factory = factoryOf<T>();
    t.dispatchTypes = {std::move(shape1), std::move(shape2)};
    t.produces = std::move(geomType);
    add(std::move(t));
  }
  template <class T>
  void physFunctor(std::string name, std::string mat1, std::string mat2, std::string physType, std::string doc) {
    TypeInfo t;
    t.kind = Kind::PhysFunctor;
    t.name = std::move(name);
    t.doc = std::move(doc);
    t.schema = T::schema();
    t.factory = factoryOf<T>();
    t.dispatchTypes = {std::move(mat1), std::move(mat2)};
    t.produces = std::move(physType);
    add(std::move(t));
  }
  template <class T>
  void lawFunctor(std::string name, std::string geomType, std::string physType, std::string doc) {
    TypeInfo t;
    t.kind = Kind::LawFunctor;
    t.name = std::move(name);
    t.doc = std::move(doc);
    t.schema = T::schema();
    t.factory = factoryOf<T>();
    t.dispatchTypes = {std::move(geomType), std::move(physType)};
    add(std::move(t));
  }
  template <class T>
  void boundFunctor(std::string name, std::string shape, std::string doc) {
    TypeInfo t;
    t.kind = Kind::BoundFunctor;
    t.name = std::move(name);
    t.doc = std::move(doc);
    t.schema = T::schema();
    t.factory = factoryOf<T>();
    t.dispatchTypes = {std::move(shape)};
    add(std::move(t));
  }
};

}  // namespace sudodem

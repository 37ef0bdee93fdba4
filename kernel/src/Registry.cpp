// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/Registry.hpp"

#include <algorithm>
#include <set>

namespace sudodem {

const char* kindName(Kind k) {
  switch (k) {
    case Kind::Shape:
      return "Shape";
    case Kind::Material:
      return "Material";
    case Kind::BoundFunctor:
      return "BoundFunctor";
    case Kind::GeomFunctor:
      return "GeomFunctor";
    case Kind::PhysFunctor:
      return "PhysFunctor";
    case Kind::LawFunctor:
      return "LawFunctor";
    case Kind::Engine:
      return "Engine";
    case Kind::Generator:
      return "Generator";
    case Kind::Action:
      return "Action";
  }
  return "?";
}

const char* paramTypeName(ParamType t) {
  switch (t) {
    case ParamType::Float:
      return "real";
    case ParamType::Int:
      return "integer";
    case ParamType::Bool:
      return "boolean";
    case ParamType::String:
      return "string";
    case ParamType::Vector3:
      return "vector3";
    case ParamType::Vector2:
      return "vector2";
    case ParamType::Quaternion:
      return "quaternion";
    case ParamType::StringList:
      return "list of strings";
    case ParamType::Json:
      return "json";
    case ParamType::Component:
      return "component";
    case ParamType::ComponentList:
      return "list of components";
  }
  return "?";
}

void Registry::add(TypeInfo info) {
  if (info.name.empty()) throw RegistryError("plugin '" + currentPlugin_ + "' registers a type without a name");
  if (info.doc.empty())
    throw RegistryError("plugin '" + currentPlugin_ + "': type " + info.name + " has no doc string");
  for (const auto& p : info.schema.params()) {
    if (p.doc.empty()) {
      throw RegistryError("plugin '" + currentPlugin_ + "': parameter '" + p.name + "' of " + info.name +
                          " has no doc string");
    }
  }
  auto it = types_.find(info.name);
  if (it != types_.end()) {
    throw RegistryError("type '" + info.name + "' is registered twice: by plugin '" + it->second.plugin +
                        "' and by plugin '" + currentPlugin_ + "'; remove one of the plugins from the plugin path");
  }
  info.plugin = currentPlugin_;
  if (!info.bases.empty()) declaredBases_[info.name] = info.bases;
  const std::string name = info.name;
  types_.emplace(name, std::move(info));
}

void Registry::declareType(const std::string& name, std::vector<std::string> bases) {
  // The SDK's own types (SphereShape, ScGeom, FrictPhys, ...) are declared by every plugin
  // that dispatches on them: the same declaration again is no conflict.
  auto it = declaredBy_.find(name);
  if (it != declaredBy_.end() && it->second != currentPlugin_ && declaredBases_[name] != bases) {
    throw RegistryError("type '" + name + "' is declared twice, with different bases: by plugin '" + it->second +
                        "' and by plugin '" + currentPlugin_ + "'");
  }
  if (it != declaredBy_.end()) return;
  declaredBy_[name] = currentPlugin_;
  declaredBases_[name] = std::move(bases);
}

const TypeInfo* Registry::find(const std::string& name) const {
  auto it = types_.find(name);
  return it == types_.end() ? nullptr : &it->second;
}

const TypeInfo* Registry::find(Kind kind, const std::string& name) const {
  const TypeInfo* t = find(name);
  return (t != nullptr && t->kind == kind) ? t : nullptr;
}

std::vector<const TypeInfo*> Registry::ofKind(Kind kind) const {
  std::vector<const TypeInfo*> out;
  for (const auto& [n, t] : types_) {
    if (t.kind == kind) out.push_back(&t);
  }
  return out;
}

std::vector<std::string> Registry::namesOfKind(Kind kind) const {
  std::vector<std::string> out;
  for (const auto* t : ofKind(kind)) out.push_back(t->name);
  return out;
}

std::vector<std::string> Registry::lineage(const std::string& name) const {
  std::vector<std::string> out{name};
  std::set<std::string> seen{name};
  // Breadth-first so that nearer bases come first.
  for (std::size_t i = 0; i < out.size(); ++i) {
    auto it = declaredBases_.find(out[i]);
    if (it == declaredBases_.end()) continue;
    for (const auto& b : it->second) {
      if (seen.insert(b).second) out.push_back(b);
    }
  }
  return out;
}

}  // namespace sudodem

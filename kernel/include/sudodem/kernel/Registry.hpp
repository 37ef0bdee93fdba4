// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sudodem/Registrar.hpp"

namespace sudodem {

/// Raised when a plugin registers something inconsistent (a duplicate name, say).
class RegistryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// All component types known to one Kernel, keyed by name (names are unique across kinds).
class Registry : public Registrar {
 public:
  /// The plugin that subsequent add() calls belong to.
  void setCurrentPlugin(std::string name) { currentPlugin_ = std::move(name); }

  using Registrar::add;
  void add(TypeInfo info) override;
  void declareType(const std::string& name, std::vector<std::string> bases) override;

  const TypeInfo* find(const std::string& name) const;
  const TypeInfo* find(Kind kind, const std::string& name) const;
  std::vector<const TypeInfo*> ofKind(Kind kind) const;
  std::vector<std::string> namesOfKind(Kind kind) const;
  const std::map<std::string, TypeInfo>& all() const { return types_; }

  /// The type itself, then its bases (nearest first), for shapes, materials, geometries
  /// and physics types.
  std::vector<std::string> lineage(const std::string& name) const;

  /// What a plugin's register function may change, so a refused plugin leaves no trace.
  struct Snapshot {
    std::map<std::string, TypeInfo> types;
    std::map<std::string, std::vector<std::string>> declaredBases;
    std::map<std::string, std::string> declaredBy;
  };
  Snapshot snapshot() const { return {types_, declaredBases_, declaredBy_}; }
  void restore(Snapshot s) {
    types_ = std::move(s.types);
    declaredBases_ = std::move(s.declaredBases);
    declaredBy_ = std::move(s.declaredBy);
  }

 private:
  std::map<std::string, TypeInfo> types_;
  std::map<std::string, std::vector<std::string>> declaredBases_;
  std::map<std::string, std::string> declaredBy_;
  std::string currentPlugin_ = "core";
};

}  // namespace sudodem

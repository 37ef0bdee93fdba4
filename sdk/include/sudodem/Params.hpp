// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sudodem/Types.hpp"

namespace sudodem {

class Component;

/// A component's parameters after validation: every key of its schema is present (defaults
/// filled in), expressions are evaluated to numbers, and nested components are built.
/// Getters throw std::logic_error only on programming errors (asking for an undeclared key).
class Params {
 public:
  Params() = default;
  explicit Params(nlohmann::json values) : values_(std::move(values)) {}

  Real real(const std::string& k) const { return at(k).get<Real>(); }
  long long integer(const std::string& k) const { return at(k).get<long long>(); }
  bool boolean(const std::string& k) const { return at(k).get<bool>(); }
  std::string string(const std::string& k) const { return at(k).get<std::string>(); }
  std::vector<std::string> strings(const std::string& k) const { return at(k).get<std::vector<std::string>>(); }
  Vector3r vector3(const std::string& k) const {
    const auto& a = at(k);
    return {a.at(0).get<Real>(), a.at(1).get<Real>(), a.at(2).get<Real>()};
  }
  Vector2r vector2(const std::string& k) const {
    const auto& a = at(k);
    return {a.at(0).get<Real>(), a.at(1).get<Real>()};
  }
  Quaternionr quaternion(const std::string& k) const {
    const auto& a = at(k);
    return Quaternionr(a.at(0).get<Real>(), a.at(1).get<Real>(), a.at(2).get<Real>(), a.at(3).get<Real>());
  }
  const nlohmann::json& json(const std::string& k) const { return at(k); }
  bool has(const std::string& k) const { return values_.contains(k); }

  /// Nested components built by the kernel for Component/ComponentList parameters.
  const std::vector<std::shared_ptr<Component>>& components(const std::string& k) const {
    static const std::vector<std::shared_ptr<Component>> none;
    auto it = components_.find(k);
    return it == components_.end() ? none : it->second;
  }
  void setComponents(const std::string& k, std::vector<std::shared_ptr<Component>> c) { components_[k] = std::move(c); }

  const nlohmann::json& values() const { return values_; }
  nlohmann::json& values() { return values_; }

 private:
  const nlohmann::json& at(const std::string& k) const {
    auto it = values_.find(k);
    if (it == values_.end()) throw std::logic_error("parameter '" + k + "' is not in the component's schema");
    return *it;
  }
  nlohmann::json values_ = nlohmann::json::object();
  std::map<std::string, std::vector<std::shared_ptr<Component>>> components_;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sudodem/Component.hpp"
#include "sudodem/Schema.hpp"
#include "sudodem/Types.hpp"

namespace sudodem {

/// The parameters and read-only attributes of a component type T, each declared once and
/// bound to the member that holds it:
///
///   static void declare(Declaration<NewtonIntegrator>& d) {
///     d.real("damping", &NewtonIntegrator::damping, 0.2, "local damping ratio").range(0, 1);
///   }
///
/// From it follow the schema (validation, --describe, --schema, the component pages), the
/// fill of a freshly built component, a stage's `set`, the parameters a checkpoint stores
/// and the engines' attribute table. A member is given by a pointer to member (of T or of
/// a base) or by a function `M& (T&)` for a member of a member.
template <class T>
class Declaration final : public DeclarationBase {
 public:
  /// Every component has a label.
  Declaration() {
    string("label", &Component::label, "", "name by which other parts of the scene refer to this component");
  }
  Declaration(const Declaration&) = default;
  Declaration& operator=(const Declaration&) = default;

  template <class M>
  Schema::Builder real(std::string name, M member, double def, std::string doc) {
    bindNumber<Real>(name, member);
    return schema_.real(std::move(name), def, std::move(doc));
  }
  template <class M>
  Schema::Builder integer(std::string name, M member, long long def, std::string doc) {
    bindNumber<long long>(name, member);
    return schema_.integer(std::move(name), def, std::move(doc));
  }
  template <class M>
  Schema::Builder boolean(std::string name, M member, bool def, std::string doc) {
    bind(
        name, member, [](auto& m, const nlohmann::json& v) { m = v.get<bool>(); },
        [](const auto& m) { return nlohmann::json(static_cast<bool>(m)); });
    return schema_.boolean(std::move(name), def, std::move(doc));
  }
  template <class M>
  Schema::Builder string(std::string name, M member, std::string def, std::string doc) {
    bind(
        name, member, [](auto& m, const nlohmann::json& v) { m = v.get<std::string>(); },
        [](const auto& m) { return nlohmann::json(m); });
    return schema_.string(std::move(name), std::move(def), std::move(doc));
  }
  /// A string parameter with a fixed set of values, held as an enumeration.
  template <class M, class E>
  Schema::Builder choice(std::string name, M member, std::vector<std::pair<std::string, E>> values, std::string def,
                         std::string doc) {
    std::vector<std::string> names;
    for (const auto& [n, e] : values) names.push_back(n);
    bind(
        name, member,
        [values](auto& m, const nlohmann::json& v) {
          for (const auto& [n, e] : values) {
            if (n == v.get<std::string>()) m = e;
          }
        },
        [values](const auto& m) {
          for (const auto& [n, e] : values) {
            if (e == m) return nlohmann::json(n);
          }
          return nlohmann::json();
        });
    auto b = schema_.string(std::move(name), std::move(def), std::move(doc));
    b.choices(std::move(names));
    return b;
  }
  template <class M>
  Schema::Builder vector3(std::string name, M member, std::array<double, 3> def, std::string doc) {
    bind(
        name, member,
        [](auto& m, const nlohmann::json& v) {
          m = Vector3r(v.at(0).get<Real>(), v.at(1).get<Real>(), v.at(2).get<Real>());
        },
        [](const auto& m) {
          return nlohmann::json::array({m[0], m[1], m[2]});
        });
    // Recorders read the components as "<name>.x", "<name>.y", "<name>.z".
    for (int k = 0; k < 3; ++k) {
      numbers_.push_back({name + "." + static_cast<char>('x' + k), [member, k](const T& t, double& out) {
                            out = static_cast<double>(access(const_cast<T&>(t), member)[k]);
                            return true;
                          }});
    }
    return schema_.vector3(std::move(name), def, std::move(doc));
  }
  template <class M>
  Schema::Builder vector2(std::string name, M member, std::array<double, 2> def, std::string doc) {
    bind(
        name, member, [](auto& m, const nlohmann::json& v) { m = Vector2r(v.at(0).get<Real>(), v.at(1).get<Real>()); },
        [](const auto& m) {
          return nlohmann::json::array({m[0], m[1]});
        });
    return schema_.add(std::move(name), ParamType::Vector2, nlohmann::json(def), std::move(doc));
  }
  /// An orientation, w, x, y, z (the kernel normalises it).
  template <class M>
  Schema::Builder quaternion(std::string name, M member, std::array<double, 4> def, std::string doc) {
    bind(
        name, member,
        [](auto& m, const nlohmann::json& v) {
          m = Quaternionr(v.at(0).get<Real>(), v.at(1).get<Real>(), v.at(2).get<Real>(), v.at(3).get<Real>());
        },
        [](const auto& m) {
          return nlohmann::json::array({m.w(), m.x(), m.y(), m.z()});
        });
    return schema_.add(std::move(name), ParamType::Quaternion, nlohmann::json(def), std::move(doc));
  }
  template <class M>
  Schema::Builder strings(std::string name, M member, std::vector<std::string> def, std::string doc) {
    bind(
        name, member, [](auto& m, const nlohmann::json& v) { m = v.get<std::vector<std::string>>(); },
        [](const auto& m) { return nlohmann::json(m); });
    return schema_.strings(std::move(name), std::move(def), std::move(doc));
  }
  /// Free-form JSON the component interprets itself (in configure()).
  template <class M>
  Schema::Builder json(std::string name, M member, nlohmann::json def, std::string doc) {
    bind(
        name, member, [](auto& m, const nlohmann::json& v) { m = v; }, [](const auto& m) { return m; });
    return schema_.json(std::move(name), std::move(def), std::move(doc));
  }
  /// Nested components of kind `kind`, built by the kernel, held as shared pointers to C.
  template <class C>
  Schema::Builder components(std::string name, std::vector<std::shared_ptr<C>> T::*member, Kind kind, std::string doc) {
    fills_.push_back({name, [name, member](T& t, const Params& p) {
                        // A stage's `set` carries values only: the built components stay.
                        if (!p.has(name)) return;
                        auto& out = t.*member;
                        out.clear();
                        for (const auto& c : p.components(name)) {
                          if constexpr (std::is_same_v<C, Component>) {
                            out.push_back(c);
                          } else {
                            out.push_back(std::dynamic_pointer_cast<C>(c));
                          }
                        }
                      }});
    return schema_.components(std::move(name), kind, std::move(doc));
  }
  /// A SudoDEM parameter that is accepted for compatibility and has no effect here: the
  /// schema shows it as ignored, and a scene that sets it gets a warning.
  Schema::Builder ignored(std::string name, ParamType type, nlohmann::json def, std::string doc) {
    auto b = schema_.add(std::move(name), type, std::move(def), std::move(doc));
    b.ignored();
    return b;
  }
  /// A read-only number for recorders ("<label>.<name>"), e.g. a measured stress: a member
  /// or a function `double (const T&)`. Given a parameter's name, it reports the value in
  /// use instead of the parameter (a Verlet distance resolved from a relative one).
  template <class M>
  void attribute(std::string name, M member, std::string doc) {
    Number n{name, [member](const T& t, double& out) {
               out = static_cast<double>(std::invoke(member, t));
               return true;
             }};
    auto it = std::find_if(numbers_.begin(), numbers_.end(), [&](const Number& x) { return x.name == name; });
    if (it != numbers_.end())
      *it = std::move(n);
    else
      numbers_.push_back(std::move(n));
    attributeDocs_.emplace_back(std::move(name), std::move(doc));
  }
  /// The default of an inherited parameter (a material's density).
  void setDefault(const std::string& name, nlohmann::json def) { schema_.setDefault(name, std::move(def)); }
  /// A stage's `set` may change the parameters of this type while the scene runs (the
  /// component's configure() runs again afterwards).
  void changeableWhileRunning() { changeable_ = true; }

  // DeclarationBase
  const Schema& schema() const override { return schema_; }
  void fill(Component& c, const Params& p) const override {
    auto& t = static_cast<T&>(c);
    for (const auto& f : fills_) f.load(t, p);
  }
  nlohmann::json save(const Component& c) const override {
    const auto& t = static_cast<const T&>(c);
    nlohmann::json out = nlohmann::json::object();
    for (const auto& s : saves_) out[s.name] = s.save(t);
    return out;
  }
  bool number(const Component& c, std::string_view name, double& out) const override {
    for (const auto& n : numbers_) {
      if (n.name == name) return n.get(static_cast<const T&>(c), out);
    }
    return false;
  }
  std::vector<std::string> numberNames() const override {
    std::vector<std::string> out;
    for (const auto& n : numbers_) out.push_back(n.name);
    return out;
  }
  const std::vector<std::pair<std::string, std::string>>& attributeDocs() const override { return attributeDocs_; }
  bool changeable() const override { return changeable_; }

 private:
  struct Fill {
    std::string name;
    std::function<void(T&, const Params&)> load;
  };
  struct Save {
    std::string name;
    std::function<nlohmann::json(const T&)> save;
  };
  struct Number {
    std::string name;
    std::function<bool(const T&, double&)> get;
  };

  template <class M>
  static decltype(auto) access(T& t, M member) {
    return std::invoke(member, t);
  }

  template <class M, class Load, class Store>
  void bind(const std::string& name, M member, Load load, Store store) {
    fills_.push_back({name, [name, member, load](T& t, const Params& p) { load(access(t, member), p.json(name)); }});
    saves_.push_back({name, [member, store](const T& t) { return store(access(const_cast<T&>(t), member)); }});
  }
  template <class Wire, class M>
  void bindNumber(const std::string& name, M member) {
    bind(
        name, member,
        [](auto& m, const nlohmann::json& v) { m = static_cast<std::remove_reference_t<decltype(m)>>(v.get<Wire>()); },
        [](const auto& m) { return nlohmann::json(static_cast<Wire>(m)); });
    // A declared attribute of the same name (the value in use) takes precedence.
    if (std::any_of(numbers_.begin(), numbers_.end(), [&](const Number& x) { return x.name == name; })) return;
    numbers_.push_back({name, [member](const T& t, double& out) {
                          out = static_cast<double>(access(const_cast<T&>(t), member));
                          return true;
                        }});
  }

  Schema schema_;
  std::vector<Fill> fills_;
  std::vector<Save> saves_;
  std::vector<Number> numbers_;
  std::vector<std::pair<std::string, std::string>> attributeDocs_;
  bool changeable_ = false;
};

}  // namespace sudodem

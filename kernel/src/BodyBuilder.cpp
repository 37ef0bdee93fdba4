// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/BodyBuilder.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "sudodem/Material.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/PlaneShape.hpp"
#include "sudodem/Shape.hpp"
#include "sudodem/Suggest.hpp"
#include "sudodem/kernel/SceneSchema.hpp"

namespace sudodem {

using nlohmann::json;

namespace {

std::string stripped(std::string s) {
  s.erase(std::remove_if(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c); }), s.end());
  return s;
}

std::string numberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.12g", v);
  return buf;
}

std::string withArticle(const std::string& name) {
  const bool vowel = !name.empty() && std::string("AEIOUaeiou").find(name.front()) != std::string::npos;
  return (vowel ? "an " : "a ") + name;
}

Vector3r vec3(const json& v) { return {v.at(0).get<Real>(), v.at(1).get<Real>(), v.at(2).get<Real>()}; }

}  // namespace

void BodyBuilder::buildAll(const json& bodies, const std::string& ptr, json& resolved) {
  if (!bodies.is_array()) {
    f_.diagnostics().error(ptr, "'bodies' must be an array, not " + jsonTypeName(bodies));
    return;
  }
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const std::string p = ptr + "/" + std::to_string(i);
    const json& spec = bodies[i];
    if (spec.is_object() && spec.contains("generate")) {
      generate(spec, p, resolved[i]);
      continue;
    }
    json filled = json::object();
    if (build(spec, p, Vector3r::Zero(), false, &filled) >= 0) resolved[i] = filled;
  }
}

void BodyBuilder::generate(const json& spec, const std::string& ptr, json& resolved) {
  auto& diag = f_.diagnostics();
  // A generator entry is a generator component whose type is under 'generate' and which
  // carries its template under 'body'.
  json genSpec = spec;
  genSpec["type"] = spec["generate"];
  genSpec.erase("generate");
  genSpec.erase("body");
  if (!spec.contains("body")) {
    diag.error(ptr, "a generator needs a 'body' template (shape, material, ...)");
    return;
  }
  const std::size_t before = diag.problems().size();
  json filledGen;
  auto gen = std::dynamic_pointer_cast<Generator>(f_.build(Kind::Generator, genSpec, ptr, &filledGen));
  if (gen) {
    filledGen["generate"] = filledGen["type"];
    filledGen.erase("type");
    filledGen["body"] = spec["body"];
    resolved = filledGen;
  }
  diag.repoint(before, ptr + "/type", ptr + "/generate");
  if (!gen) return;
  template_ = &spec["body"];
  templatePtr_ = ptr + "/body";
  struct End {
    BodyBuilder& b;
    ~End() { b.endGenerator(); }
  } end{*this};
  try {
    gen->generate(*this);
  } catch (const Aborted&) {
  } catch (const InputError& e) {
    for (const auto& p : e.problems()) diag.error(ptr + p.pointer, p.message);
  } catch (const ParamError& e) {
    diag.error(ptr + e.pointer(), gen->typeName + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    diag.error(ptr, gen->typeName + ": " + e.what());
  }
}

BodyId BodyBuilder::build(const json& spec, const std::string& ptr, const Vector3r& offset, bool isTemplate,
                          json* filled) {
  auto& diag = f_.diagnostics();
  const SceneSchema& schema = isTemplate ? SceneSchema::bodyTemplate() : SceneSchema::body();
  std::map<std::string, ComponentFactory::Check> checks;
  checks["material"] = [this](const json& v, const std::string& p) -> std::optional<json> {
    auto m = materialIndex(v, p);
    if (!m) return std::nullopt;
    return json(*m);
  };
  const bool flat = scene_.dimension == 2;
  checks["ori"] = [this, &schema, flat](const json& v, const std::string& p) -> std::optional<json> {
    if (v.is_string() && stripped(v.get<std::string>()) == "randomOrientation()") {
      const Quaternionr q = flat ? randomTurnAboutZ() : randomOrientation();
      return json::array({q.w(), q.x(), q.y(), q.z()});
    }
    if (flat && (v.is_number() || v.is_string())) {
      auto angle = f_.number(v, p, "'ori' (the angle about z)");
      if (!angle) return std::nullopt;
      return json::array({std::cos(*angle / 2), 0.0, 0.0, std::sin(*angle / 2)});
    }
    if (v.is_number()) {
      f_.diagnostics().error(p,
                             "'ori' must be a quaternion [w, x, y, z] or \"randomOrientation()\" in a 3D scene; "
                             "a single angle (about z) is for 2D scenes (\"dimension\": 2)");
      return std::nullopt;
    }
    auto q = f_.value(*schema.schema.find("ori"), v, p);
    if (!q || !flat) return q;
    // A 2D body turns about z only: a quaternion [w, 0, 0, z]. Rounding in a quaternion
    // computed elsewhere is forgiven, and then removed, so that nothing turns out of the plane.
    const double x = (*q)[1].get<double>(), y = (*q)[2].get<double>();
    if (std::abs(x) > 1e-12 || std::abs(y) > 1e-12) {
      f_.diagnostics().error(p,
                             "in a 2D scene a body turns about z only: 'ori' must be the angle about z (rad) or a "
                             "quaternion [w, 0, 0, z], not one with x = " +
                                 numberText(x) + ", y = " + numberText(y) + " (after normalisation)");
      return std::nullopt;
    }
    (*q)[1] = 0.0;
    (*q)[2] = 0.0;
    return q;
  };
  // In a 2D scene bodies lie in z = 0 and stay there: a blocked degree of freedom keeps its
  // velocity, so a z velocity would carry the body out of the plane.
  auto inPlane = [this, &schema, flat](const char* key, std::string why) {
    return [this, &schema, flat, key, why](const json& v, const std::string& p) -> std::optional<json> {
      auto x = f_.value(*schema.schema.find(key), v, p);
      if (!x || !flat) return x;
      const double z = (*x)[2].get<double>();
      if (z != 0) {
        f_.diagnostics().error(
            p, "in a 2D scene " + why + ": '" + key + "' must have z = 0 ([x, y] or [x, y, 0]), not " + numberText(z));
        return std::nullopt;
      }
      return x;
    };
  };
  checks["pos"] = inPlane("pos", "bodies lie in the plane z = 0");
  checks["vel"] =
      inPlane("vel", "bodies move in the plane z = 0 (the z translation is blocked and keeps its velocity)");
  checks["angVel"] = [this, &schema, flat](const json& v, const std::string& p) -> std::optional<json> {
    if (!flat) return f_.value(*schema.schema.find("angVel"), v, p);
    if (v.is_number() || v.is_string()) {
      auto w = f_.number(v, p, "'angVel' (the spin about z)");
      if (!w) return std::nullopt;
      return json::array({0.0, 0.0, *w});
    }
    if (v.is_array() && v.size() == 2) {
      f_.diagnostics().error(
          p, "in a 2D scene 'angVel' is the spin about z: a number (rad/s) or [0, 0, wz], not a 2-vector");
      return std::nullopt;
    }
    auto w = f_.value(*schema.schema.find("angVel"), v, p);
    if (!w) return std::nullopt;
    if ((*w)[0].get<double>() != 0 || (*w)[1].get<double>() != 0) {
      f_.diagnostics().error(p,
                             "in a 2D scene a body spins about z only: 'angVel' must be a number (rad/s) or [0, 0, "
                             "wz], not one with x = " +
                                 numberText((*w)[0].get<double>()) + ", y = " + numberText((*w)[1].get<double>()));
      return std::nullopt;
    }
    return w;
  };
  checks["inertia"] = [this](const json& v, const std::string& p) -> std::optional<json> {
    // Three moments in 2D too: a 2-vector must not be taken for [Ixx, Iyy, 0].
    auto xs = f_.numbers(v, p, 3, "'inertia' (the principal moments [Ixx, Iyy, Izz])");
    if (!xs) return std::nullopt;
    for (std::size_t k = 0; k < 3; ++k) {
      if (!((*xs)[k] > 0)) {
        f_.diagnostics().error(p + "/" + std::to_string(k),
                               "each principal moment of 'inertia' must be > 0, not " + numberText((*xs)[k]));
        return std::nullopt;
      }
    }
    return json(*xs);
  };
  checks["blockedDOFs"] = [this](const json& v, const std::string& p) -> std::optional<json> {
    auto bits = parseDofs(v, p);
    if (!bits) return std::nullopt;
    return json(*bits);
  };
  auto params = f_.validateObject(schema, spec, ptr, checks);
  if (!params) return -1;
  const json& val = params->values();

  int material = 0;
  const int nMaterials = static_cast<int>(scene_.materials.size());
  if (val["material"].is_null()) {
    // SudoDEM's rule: a body without a material takes the last one defined.
    if (nMaterials == 0) {
      diag.error(ptr, "the body has no 'material' and the scene defines no materials");
      return -1;
    }
    material = nMaterials - 1;
  } else {
    material = val["material"].get<int>();
  }
  const auto& comps = params->components("shape");
  auto shape = comps.empty() ? nullptr : std::dynamic_pointer_cast<Shape>(comps.front());
  if (!shape) return -1;
  if (!fitsScene(*shape, spec, ptr)) return -1;
  if (!scene_.materials[static_cast<std::size_t>(material)]) return -1;  // its error is reported already

  const Vector3r pos = offset + vec3(val["pos"]);
  if (flat && pos.z() != 0) {
    // The template said z = 0: the generator placed the body out of the plane.
    diag.error(ptr, "in a 2D scene bodies lie in the plane z = 0, but this one would be at z = " + numberText(pos.z()) +
                        " (the generator's position " + numberText(offset.z()) + " plus 'pos')");
    return -1;
  }
  const auto& o = val["ori"];
  const Quaternionr ori(o[0].get<Real>(), o[1].get<Real>(), o[2].get<Real>(), o[3].get<Real>());
  const Vector3r vel = vec3(val["vel"]), angVel = vec3(val["angVel"]), color = vec3(val["color"]);
  const bool fixed = val["fixed"].is_null() ? shape->fixedByDefault() : val["fixed"].get<bool>();
  const auto blocked = val["blockedDOFs"].get<std::uint8_t>();
  const std::string label = val["label"].get<std::string>();

  auto& b = scene_.bodies;
  const Material& mat = *scene_.materials[static_cast<std::size_t>(material)];
  if (shapeNames_ != nullptr) {
    const auto& names = *shapeNames_;
    shape->shapeType = static_cast<int>(std::find(names.begin(), names.end(), shape->typeName) - names.begin());
  }
  const BodyId id = b.add(shape, material, pos);
  const auto i = static_cast<std::size_t>(id);
  MassProperties mp = shape->massProperties(mat.density);
  const bool massGiven = !val["mass"].is_null(), inertiaGiven = !val["inertia"].is_null();
  if (massGiven) {
    const Real m = val["mass"].get<Real>();
    // The shape's mass distribution with another total: as a material of another density would give.
    if (!inertiaGiven && mp.mass > 0) mp.inertia *= m / mp.mass;
    mp.mass = m;
  }
  if (inertiaGiven) mp.inertia = vec3(val["inertia"]);
  b.mass[i] = mp.mass;
  b.inertia[i] = mp.inertia;
  // Most shapes are given in their principal frame: their orientation stays bit for bit the
  // scene's (a product with the identity and a renormalisation would round it).
  const bool turned = mp.principalFrame.coeffs() != Quaternionr::Identity().coeffs();
  b.ori[i] = turned ? Quaternionr((ori * mp.principalFrame).normalized()) : ori;
  b.vel[i] = vel;
  b.angVel[i] = angVel;
  b.color[i] = color;
  b.label[i] = label;
  std::uint8_t dofs = fixed ? DOF_ALL : DOF_NONE;
  dofs = static_cast<std::uint8_t>(dofs | blocked);
  if (scene_.dimension == 2) dofs = static_cast<std::uint8_t>(dofs | DOF_Z | DOF_RX | DOF_RY);
  b.blockedDOFs[i] = dofs;
  constexpr std::uint8_t kRotations = DOF_RX | DOF_RY | DOF_RZ;
  if (massGiven && !inertiaGiven && !(mp.inertia.minCoeff() > 0) && (dofs & kRotations) != kRotations) {
    diag.error(ptr + "/mass", withArticle(shape->typeName) +
                                  " has no inertia of its own to go with the 'mass'; give 'inertia' "
                                  "too, or block the body's rotations (\"blockedDOFs\": \"XYZ\")");
  }
  if (dofs != DOF_ALL && !(mp.mass > 0)) {
    diag.error(ptr, "the body is not fixed but has no mass (" +
                        std::string(shape->volume() > 0 ? "its material's density is 0"
                                                        : "a " + shape->typeName + " has no volume") +
                        "); make it \"fixed\": true" + (shape->volume() > 0 ? " or give it a denser material" : ""));
  }
  // Aspherical bodies start with the angular momentum of their initial spin.
  if (b.aspherical[i]) {
    const Matrix3r R = b.ori[i].toRotationMatrix();
    b.angMom[i] = R * mp.inertia.asDiagonal() * R.transpose() * angVel;
  }
  if (filled != nullptr) {
    auto& out = *filled;
    out["shape"] = val["shape"];
    out["material"] = spec.contains("material") ? spec["material"] : json(material);
    out["pos"] = {pos.x(), pos.y(), pos.z()};
    out["ori"] = {ori.w(), ori.x(), ori.y(), ori.z()};
    out["vel"] = {vel.x(), vel.y(), vel.z()};
    out["angVel"] = {angVel.x(), angVel.y(), angVel.z()};
    out["fixed"] = dofs == DOF_ALL;
    std::string letters;
    for (int k = 0; k < 6; ++k) {
      if (dofs & (1u << k)) letters += "xyzXYZ"[k];
    }
    out["blockedDOFs"] = letters;
    out["color"] = {color.x(), color.y(), color.z()};
    out["label"] = label;
    if (massGiven) out["mass"] = mp.mass;
    if (inertiaGiven) out["inertia"] = {mp.inertia.x(), mp.inertia.y(), mp.inertia.z()};
  }
  lastRadius_ = shape->boundingRadius();
  ++scene_.bodiesVersion;
  return id;
}

BodyId BodyBuilder::emit(const Vector3r& offset, const Variables& vars) {
  auto& expr = f_.expression();
  for (const auto& [k, v] : vars) {
    // Remember what a generator variable shadows, to restore it after the generator.
    if (!shadowed_.count(k)) {
      shadowed_[k] = expr.hasVariable(k) ? std::optional<double>(expr.variable(k)) : std::nullopt;
    }
    expr.setVariable(k, v);
  }
  const BodyId id = build(*template_, templatePtr_, offset, true);
  if (id < 0) throw Aborted{};
  return id;
}

BodyId BodyBuilder::buildTemplate(const json& spec, const std::string& ptr, const Vector3r& offset,
                                  const Variables& vars) {
  auto& expr = f_.expression();
  for (const auto& [k, v] : vars) {
    if (!shadowed_.count(k)) {
      shadowed_[k] = expr.hasVariable(k) ? std::optional<double>(expr.variable(k)) : std::nullopt;
    }
    expr.setVariable(k, v);
  }
  struct End {
    BodyBuilder& b;
    ~End() { b.endGenerator(); }
  } end{*this};
  return build(spec, ptr, offset, true);
}

void BodyBuilder::retractLast() {
  auto& b = scene_.bodies;
  if (b.size() == 0) return;
  auto pop = [](auto& v) { v.pop_back(); };
  pop(b.pos);
  pop(b.vel);
  pop(b.angVel);
  pop(b.angMom);
  pop(b.force);
  pop(b.torque);
  pop(b.inertia);
  pop(b.ori);
  pop(b.mass);
  pop(b.radius);
  pop(b.blockedDOFs);
  pop(b.aspherical);
  pop(b.shape);
  pop(b.shapeType);
  pop(b.material);
  pop(b.aabbMin);
  pop(b.aabbMax);
  pop(b.label);
  pop(b.color);
  ++scene_.bodiesVersion;
}

void BodyBuilder::endGenerator() {
  auto& expr = f_.expression();
  for (const auto& [k, old] : shadowed_) {
    if (old)
      expr.setVariable(k, *old);
    else
      expr.removeVariable(k);
  }
  shadowed_.clear();
}

/// Uniform on SO(3) (Shoemake's subgroup algorithm).
Quaternionr BodyBuilder::randomOrientation() {
  const double u1 = rng_.uniform01(), u2 = rng_.uniform01(), u3 = rng_.uniform01();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const double t1 = 2 * std::numbers::pi * u2, t2 = 2 * std::numbers::pi * u3;
  return Quaternionr(b * std::cos(t2), a * std::sin(t1), a * std::cos(t1), b * std::sin(t2)).normalized();
}

/// Uniform on the turns about z: the orientations of a 2D body.
Quaternionr BodyBuilder::randomTurnAboutZ() {
  const double angle = 2 * std::numbers::pi * rng_.uniform01();
  return Quaternionr(std::cos(angle / 2), 0, 0, std::sin(angle / 2));
}

bool BodyBuilder::fitsScene(const Shape& shape, const json& spec, const std::string& ptr) {
  const int dim = scene_.dimension;
  if (shape.fitsDimension(dim)) return true;
  const std::string p = ptr + "/shape";
  if (dim == 2 && PlaneShape::is(shape) && static_cast<const PlaneShape&>(shape).axis == 2) {
    const json* s = spec.is_object() && spec.contains("shape") ? &spec["shape"] : nullptr;
    const bool atAxis = s != nullptr && s->is_object() && s->contains("axis");
    f_.diagnostics().error(
        atAxis ? p + "/axis" : p,
        withArticle(shape.typeName) +
            " with axis 2 (normal to z) cannot be used in a 2D scene "
            "(\"dimension\": 2): the bodies lie in the x-y plane, where a wall is a line; use axis 0 "
            "(normal x) or 1 (normal y)");
    return false;
  }
  const int other = dim == 2 ? 3 : 2;
  const std::string what = shape.fitsDimension(other) ? " is a " + std::to_string(other) + "D shape and" : "";
  const std::string scene = dim == 2 ? "a 2D scene (\"dimension\": 2)" : "a 3D scene (\"dimension\": 3, the default)";
  const auto names = f_.shapesFitting(dim);
  f_.diagnostics().error(p, withArticle(shape.typeName) + what + " cannot be used in " + scene + "; shapes that fit " +
                                (dim == 2 ? "a 2D" : "a 3D") +
                                " scene: " + (names.empty() ? std::string("(none registered)") : joinNames(names)));
  return false;
}

std::optional<std::uint8_t> BodyBuilder::parseDofs(const json& v, const std::string& ptr) {
  if (!v.is_string()) {
    f_.diagnostics().error(ptr, "'blockedDOFs' must be a string of the letters xyzXYZ, not " + jsonTypeName(v));
    return std::nullopt;
  }
  static const std::string letters = "xyzXYZ";
  static const std::uint8_t bitOf[] = {DOF_X, DOF_Y, DOF_Z, DOF_RX, DOF_RY, DOF_RZ};
  std::uint8_t bits = 0;
  for (char c : v.get<std::string>()) {
    const auto k = letters.find(c);
    if (k == std::string::npos) {
      f_.diagnostics().error(ptr, std::string("'blockedDOFs' has the letter '") + c +
                                      "'; use x, y, z (translation) and X, Y, Z (rotation)");
      return std::nullopt;
    }
    bits = static_cast<std::uint8_t>(bits | bitOf[k]);
  }
  return bits;
}

std::optional<int> BodyBuilder::materialIndex(const json& v, const std::string& ptr) {
  auto& diag = f_.diagnostics();
  const int n = static_cast<int>(scene_.materials.size());
  if (v.is_string()) {
    auto l = labels_.find(v.get<std::string>());
    if (l != labels_.end()) return l->second;
    std::vector<std::string> names;
    for (const auto& [k, unused] : labels_) names.push_back(k);
    diag.error(ptr, unknownNameMessage("unknown material label", v.get<std::string>(), "", names, "labels",
                                       "(no material has a label)"));
    return std::nullopt;
  }
  if (v.is_number_integer() || v.is_number_unsigned()) {
    const long long k = v.get<long long>();
    if (k < 0 || k >= n) {
      diag.error(ptr, "material index " + std::to_string(k) + " is out of range (the scene has " + std::to_string(n) +
                          (n == 1 ? " material)" : " materials)"));
      return std::nullopt;
    }
    return static_cast<int>(k);
  }
  diag.error(ptr, "'material' must be a material label or index, not " + jsonTypeName(v));
  return std::nullopt;
}

}  // namespace sudodem

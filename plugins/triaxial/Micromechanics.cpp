// SPDX-License-Identifier: GPL-3.0-or-later
#include "Micromechanics.hpp"

#include <limits>

#include "ContactStress.hpp"
#include "sudodem/ParamError.hpp"

namespace sudodem::triaxial {

namespace {
constexpr const char* kPairs[6] = {"xx", "yy", "zz", "xy", "xz", "yz"};
}

Micromechanics::Micromechanics(const Params& p) : Engine(p) { readParams(p); }

void Micromechanics::readParams(const Params& p) {
  walls_ = p.strings("walls");
  volume_ = p.real("volume");
  wallContacts_ = p.boolean("wallContacts");
  contactPlane_ = p.string("wallBranch") == "contactPoint";
}

bool Micromechanics::applyParams(const Params& merged) {
  readParams(merged);
  if (merged.has("dead")) dead = merged.boolean("dead");
  if (scene_ != nullptr) box_ = volume_ > 0 && walls_.empty() ? BoxWalls() : BoxWalls::find(*scene_, walls_, "/walls");
  iter_ = -1;
  return true;
}

Schema Micromechanics::schema() {
  Schema s = Engine::baseSchema();
  s.real("volume", 0, "volume the stress and porosity refer to; 0: the box of the six walls (current positions)")
      .min(0)
      .units("m^3");
  s.strings("walls", {},
            "labels of the six walls (x-, x+, y-, y+, z-, z+) whose box gives the volume; empty: the scene's walls, "
            "two per axis (needed only when 'volume' is 0)");
  s.boolean("wallContacts", true,
            "include particle-wall contacts in the stress tensor (their branch vector ends at the wall's plane); the "
            "fabric tensor and coordination numbers always count particle-particle contacts only");
  s.string("wallBranch", "contactPoint",
           "where the branch vector of a particle-wall contact ends: 'contactPoint' (the contact point projected onto "
           "the wall plane: the exact boundary average, couples of uneven wall pressure included) or 'wallPosition' "
           "(the wall body's position, as SudoDEM and the CompressionEngine)")
      .choices({"contactPoint", "wallPosition"});
  return s;
}

void Micromechanics::setup(Scene& scene) {
  scene_ = &scene;
  if (volume_ > 0 && walls_.empty()) return;
  try {
    box_ = BoxWalls::find(scene, walls_, "/walls");
  } catch (const ParamError& e) {
    if (!walls_.empty()) throw;
    throw ParamError("/volume", std::string("'volume' is 0, so the volume is the box of six walls, but ") + e.what() +
                                    "; or give the volume (m^3) with 'volume'");
  }
}

Real Micromechanics::volume() const {
  if (volume_ > 0) return volume_;
  if (scene_ == nullptr || !box_.valid()) return 0;
  return box_.size(*scene_).prod();
}

void Micromechanics::update() const {
  if (scene_ == nullptr) return;
  const Scene& s = *scene_;
  if (iter_ == s.iter && version_ == s.bodiesVersion && contactCount_ == s.contacts.size()) return;
  iter_ = s.iter;
  version_ = s.bodiesVersion;
  contactCount_ = s.contacts.size();
  Values v;
  const std::size_t n = s.bodies.size();
  std::vector<int> perBody(n, 0);
  for (const Contact& c : s.contacts) {
    if (!carriesForce(c)) continue;
    const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
    const bool p1 = isParticle(s, i1), p2 = isParticle(s, i2);
    if (p1 && p2) {
      ++v.contacts;
      ++perBody[i1];
      ++perBody[i2];
      const Vector3r& nn = c.geom->normal;
      v.fabric += nn * nn.transpose();
    } else if (p1 || p2) {
      ++v.wallContacts;
    }
  }
  if (v.contacts > 0) v.fabric /= static_cast<Real>(v.contacts);
  v.stressSum = loveWeberSum(s, wallContacts_, contactPlane_ ? WallBranch::ContactPlane : WallBranch::BodyPosition);
  long long n0 = 0, n1 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!isParticle(s, i)) continue;
    ++v.particles;
    v.solidVolume += s.bodies.shape[i]->volume();
    if (perBody[i] == 0) ++n0;
    if (perBody[i] == 1) ++n1;
  }
  v.rattlers = n0 + n1;
  if (v.particles > 0) v.coordination = 2.0 * static_cast<Real>(v.contacts) / static_cast<Real>(v.particles);
  const long long active = v.particles - n0 - n1;
  // Thornton's mechanical coordination number: particles with fewer than two contacts
  // carry no stable load and are left out.
  if (active > 0) v.mechanicalCoordination = static_cast<Real>(2 * v.contacts - n1) / static_cast<Real>(active);
  v_ = v;
}

std::vector<std::string> Micromechanics::attributeNames() const {
  std::vector<std::string> n;
  for (const char* k : kPairs) n.push_back(std::string("stress.") + k);
  for (const char* k : kPairs) n.push_back(std::string("fabric.") + k);
  for (const char* k : {"p", "q", "coordination", "mechanicalCoordination", "rattlers", "contacts", "wallContacts",
                        "particles", "porosity", "voidRatio", "volume", "solidVolume"})
    n.emplace_back(k);
  return n;
}

bool Micromechanics::attribute(std::string_view name, double& out) const {
  update();
  const Real vol = volume();
  const auto comp = [](std::string_view s, int& i, int& j) {
    if (s.size() != 2 || s[0] < 'x' || s[0] > 'z' || s[1] < 'x' || s[1] > 'z') return false;
    i = s[0] - 'x';
    j = s[1] - 'x';
    return true;
  };
  int i = 0, j = 0;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (name.substr(0, 7) == "stress." && comp(name.substr(7), i, j)) {
    out = vol > 0 ? v_.stressSum(i, j) / vol : nan;
  } else if (name.substr(0, 7) == "fabric." && comp(name.substr(7), i, j)) {
    out = v_.fabric(i, j);
  } else if (name == "p" || name == "q") {
    const auto [p, q] = vol > 0 ? meanAndDeviatoric(v_.stressSum / vol) : std::pair<Real, Real>{nan, nan};
    out = name == "p" ? p : q;
  } else if (name == "coordination") {
    out = v_.coordination;
  } else if (name == "mechanicalCoordination") {
    out = v_.mechanicalCoordination;
  } else if (name == "rattlers") {
    out = static_cast<double>(v_.rattlers);
  } else if (name == "contacts") {
    out = static_cast<double>(v_.contacts);
  } else if (name == "wallContacts") {
    out = static_cast<double>(v_.wallContacts);
  } else if (name == "particles") {
    out = static_cast<double>(v_.particles);
  } else if (name == "porosity") {
    out = vol > 0 ? 1 - v_.solidVolume / vol : nan;
  } else if (name == "voidRatio") {
    out = v_.solidVolume > 0 ? vol / v_.solidVolume - 1 : nan;
  } else if (name == "volume") {
    out = vol;
  } else if (name == "solidVolume") {
    out = v_.solidVolume;
  } else {
    return false;
  }
  return true;
}

}  // namespace sudodem::triaxial

// SPDX-License-Identifier: GPL-3.0-or-later
#include "Micromechanics.hpp"

#include <limits>

#include "sudodem/ParamError.hpp"

namespace sudodem::triaxial {

void Micromechanics::declare(Declaration<Micromechanics>& d) {
  // The volume in use, declared before the parameter 'volume' (0: the box of the walls), so
  // that "<label>.volume" reads the volume the averages divide by
  // (docs/components/Micromechanics.md, Attributes).
  d.attribute(
      "volume", [](const Micromechanics& m) { return m.volume(); },
      "the volume the averages divide by (m^3): 'volume' if given, else the box of the walls");

  d.real("volume", &Micromechanics::volume_, 0,
         "volume the stress and porosity refer to; 0: the box of the six walls (current positions)")
      .min(0)
      .units("m^3");
  d.strings("walls", &Micromechanics::walls_, {},
            "labels of the six walls (x-, x+, y-, y+, z-, z+) whose box gives the volume; empty: the scene's walls, "
            "two per axis (needed only when 'volume' is 0)");
  d.boolean("wallContacts", &Micromechanics::wallContacts_, true,
            "include particle-wall contacts in the stress tensor (their branch vector ends at the wall's plane); the "
            "fabric tensor and coordination numbers always count particle-particle contacts only");
  d.choice("wallBranch", &Micromechanics::wallBranch_,
           std::vector<std::pair<std::string, WallBranch>>{{"contactPoint", WallBranch::ContactPlane},
                                                           {"wallPosition", WallBranch::BodyPosition}},
           "contactPoint",
           "where the branch vector of a particle-wall contact ends: 'contactPoint' (the contact point projected onto "
           "the wall plane: the exact boundary average, couples of uneven wall pressure included) or 'wallPosition' "
           "(the wall body's position, as SudoDEM and the CompressionEngine)");
  d.changeableWhileRunning();

  // The six independent components first, then the transposed ones.
  constexpr int kPairs[9][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}, {1, 0}, {2, 0}, {2, 1}};
  const auto pairName = [](const int ij[2]) {
    return std::string{static_cast<char>('x' + ij[0]), static_cast<char>('x' + ij[1])};
  };
  for (const auto& ij : kPairs) {
    const int i = ij[0], j = ij[1];
    d.attribute(
        "stress." + pairName(ij), [i, j](const Micromechanics& m) { return m.stress()(i, j); },
        "component of the Love-Weber stress tensor over the volume (Pa, compression positive)");
  }
  for (const auto& ij : kPairs) {
    const int i = ij[0], j = ij[1];
    d.attribute(
        "fabric." + pairName(ij), [i, j](const Micromechanics& m) { return m.values().fabric(i, j); },
        "component of the fabric tensor: the mean of n n over the particle-particle contacts");
  }
  d.attribute(
      "p", [](const Micromechanics& m) { return meanAndDeviatoric(m.stress()).first; }, "mean stress tr(s)/3 (Pa)");
  d.attribute(
      "q", [](const Micromechanics& m) { return meanAndDeviatoric(m.stress()).second; },
      "deviatoric stress sqrt(3/2 s':s') (Pa)");
  d.attribute(
      "coordination", [](const Micromechanics& m) { return m.values().coordination; },
      "coordination number 2 Nc / Np (particle-particle contacts)");
  d.attribute(
      "mechanicalCoordination", [](const Micromechanics& m) { return m.values().mechanicalCoordination; },
      "Thornton's mechanical coordination number: particles with fewer than two contacts left out");
  d.attribute(
      "rattlers", [](const Micromechanics& m) { return m.values().rattlers; },
      "particles with fewer than two contacts");
  d.attribute(
      "contacts", [](const Micromechanics& m) { return m.values().contacts; },
      "force-carrying particle-particle contacts");
  d.attribute(
      "wallContacts", [](const Micromechanics& m) { return m.values().wallContacts; },
      "force-carrying particle-wall contacts");
  d.attribute(
      "particles", [](const Micromechanics& m) { return m.values().particles; },
      "particles (bodies that are not walls)");
  d.attribute(
      "porosity",
      [](const Micromechanics& m) {
        const Real vol = m.volume();
        return vol > 0 ? 1 - m.values().solidVolume / vol : std::numeric_limits<double>::quiet_NaN();
      },
      "porosity 1 - solidVolume / volume");
  d.attribute(
      "voidRatio",
      [](const Micromechanics& m) {
        const Real vs = m.values().solidVolume;
        return vs > 0 ? m.volume() / vs - 1 : std::numeric_limits<double>::quiet_NaN();
      },
      "void ratio volume / solidVolume - 1");
  d.attribute(
      "solidVolume", [](const Micromechanics& m) { return m.values().solidVolume; }, "volume of the particles (m^3)");
}

void Micromechanics::configure() {
  if (scene_ != nullptr) box_ = volume_ > 0 && walls_.empty() ? BoxWalls() : BoxWalls::find(*scene_, walls_, "/walls");
  iter_ = -1;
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
  v.stressSum = loveWeberSum(s, wallContacts_, wallBranch_);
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

const Micromechanics::Values& Micromechanics::values() const {
  update();
  return v_;
}

Matrix3r Micromechanics::stress() const {
  const Real vol = volume();
  const Matrix3r& sum = values().stressSum;
  return vol > 0 ? Matrix3r(sum / vol) : Matrix3r::Constant(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace sudodem::triaxial

// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/SetFriction.hpp"

#include <numbers>
#include <stdexcept>

#include "sudodem/Functors.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/Suggest.hpp"

namespace sudodem {

void SetFriction::declare(Declaration<SetFriction>& d) {
  d.string("material", &SetFriction::material_, "", "label of the material to change").required();
  d.real("frictionAngle", &SetFriction::frictionAngle_, 0, "the new friction angle (e.g. \"atan(0.5)\")")
      .range(0, std::numbers::pi / 2)
      .units("rad")
      .required();
}

int SetFriction::findMaterial(const Scene& scene) const {
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    if (scene.materials[i] && scene.materials[i]->label == material_) return static_cast<int>(i);
  }
  return -1;
}

void SetFriction::check(const Scene& scene) const {
  const int m = findMaterial(scene);
  if (m < 0) {
    std::vector<std::string> names;
    for (const auto& mat : scene.materials) {
      if (mat && !mat->label.empty()) names.push_back(mat->label);
    }
    throw ParamError("/material", unknownNameMessage("no material has the label", material_, "", names, "labels",
                                                     "(no material has a label)"));
  }
  const auto& mat = *scene.materials[static_cast<std::size_t>(m)];
  if (!mat.parameters.contains("frictionAngle"))
    throw ParamError("/material", "material '" + material_ + "' (" + mat.typeName + ") has no friction angle");
}

void SetFriction::apply(Scene& scene) {
  const int m = findMaterial(scene);
  if (m < 0) throw std::runtime_error("SetFriction: no material '" + material_ + "'");
  Material& mat = *scene.materials[static_cast<std::size_t>(m)];
  if (!mat.setFrictionAngle(frictionAngle_))
    throw std::runtime_error("SetFriction: material '" + material_ + "' (" + mat.typeName +
                             ") cannot change its friction angle");
  mat.parameters["frictionAngle"] = frictionAngle_;
  const auto& b = scene.bodies;
  std::size_t n = 0;
  for (Contact& c : scene.contacts) {
    if (!c.phys || c.ip2 == nullptr) continue;
    if (b.material[static_cast<std::size_t>(c.id1)] != m && b.material[static_cast<std::size_t>(c.id2)] != m) continue;
    // A fresh physics object from the contact's own Ip2 functor, built with its geometry.
    Contact fresh;
    fresh.id1 = c.id1;
    fresh.id2 = c.id2;
    fresh.geom = std::move(c.geom);
    const Material& m1 = scene.materialOf(c.id1);
    const Material& m2 = scene.materialOf(c.id2);
    if (c.ip2Swapped)
      c.ip2->invoke(scene, m2, m1, fresh);
    else
      c.ip2->invoke(scene, m1, m2, fresh);
    c.geom = std::move(fresh.geom);
    if (fresh.phys && c.phys->adoptFriction(*fresh.phys)) ++n;
  }
  lastUpdated_ = n;
}

}  // namespace sudodem

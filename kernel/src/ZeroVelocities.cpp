// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/ZeroVelocities.hpp"

namespace sudodem {

void ZeroVelocities::declare(Declaration<ZeroVelocities>& d) {
  d.boolean("includeFixed", &ZeroVelocities::includeFixed_, false,
            "also stop fixed bodies (a wall moved by an engine at a prescribed velocity keeps it otherwise)");
}

void ZeroVelocities::apply(Scene& scene) {
  auto& b = scene.bodies;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (!includeFixed_ && b.isFixed(static_cast<BodyId>(i))) continue;
    b.vel[i].setZero();
    b.angVel[i].setZero();
    // Aspherical bodies integrate rotation from the angular momentum.
    b.angMom[i].setZero();
  }
}

}  // namespace sudodem

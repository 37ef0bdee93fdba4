// SPDX-License-Identifier: GPL-3.0-or-later
#include "ForceResetter.hpp"

#include <algorithm>

namespace sudodem {

void ForceResetter::run(Scene& scene) {
  auto& b = scene.bodies;
  std::fill(b.force.begin(), b.force.end(), Vector3r::Zero());
  std::fill(b.torque.begin(), b.torque.end(), Vector3r::Zero());
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Declaration.hpp"
#include "sudodem/SphereShape.hpp"

namespace sudodem {

/// A sphere of given radius (the SDK's SphereShape, which other plugins read).
class Sphere final : public SphereShape {
 public:
  static constexpr const char* kTypeName = "Sphere";
  static constexpr const char* kTypeDoc = "A sphere of given radius; inertia 2/5 m r^2.";
  using Super = SphereShape;
  static void declare(Declaration<Sphere>& d) {
    d.real("radius", &Sphere::radius, 0, "sphere radius").required().min(0, true).units("m");
  }
};

}  // namespace sudodem

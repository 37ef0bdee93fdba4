// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Engine.hpp"

namespace sudodem {

/// Leapfrog integration of translation and rotation with SudoDEM's local damping.
class NewtonIntegrator final : public Engine {
 public:
  static constexpr const char* kTypeName = "NewtonIntegrator";
  static constexpr const char* kTypeDoc =
      "Leapfrog integration with SudoDEM's local damping; gravity; blocked DOFs; angular-momentum integration of "
      "aspherical bodies.";
  static void declare(Declaration<NewtonIntegrator>& d);
  void setup(Scene& scene) override;
  void run(Scene& scene) override;

  Real damping = 0.2;
  Vector3r gravity = Vector3r::Zero();
  bool exactAsphericalRot = true;

  /// Translational plus rotational kinetic energy of all bodies.
  static Real kineticEnergy(const Scene& scene);

 private:
  const Scene* scene_ = nullptr;
};

}  // namespace sudodem

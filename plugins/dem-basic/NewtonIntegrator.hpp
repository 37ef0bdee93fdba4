// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Engine.hpp"

namespace sudodem {

/// Leapfrog integration of translation and rotation with SudoDEM's local damping.
class NewtonIntegrator : public Engine {
 public:
  explicit NewtonIntegrator(const Params& p);
  static Schema schema();
  void setup(Scene& scene) override;
  void run(Scene& scene) override;
  bool attribute(std::string_view name, double& out) const override;
  std::vector<std::string> attributeNames() const override;

  Real damping;
  Vector3r gravity;
  bool exactAsphericalRot;

  /// Translational plus rotational kinetic energy of all bodies.
  static Real kineticEnergy(const Scene& scene);

 private:
  const Scene* scene_ = nullptr;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "BoxWalls.hpp"
#include "sudodem/Engine.hpp"

namespace sudodem::triaxial {

/// Packing measures for recorders (YADE's bodyStressTensors/getStress, fabricTensor,
/// avgNumInteractions, porosity): the Love–Weber stress tensor, the fabric tensor, the
/// coordination numbers and the porosity. Computed when read, once per step.
class Micromechanics : public Engine {
 public:
  explicit Micromechanics(const Params& p);
  static Schema schema();

  void setup(Scene& scene) override;
  void run(Scene&) override {}

  bool attribute(std::string_view name, double& out) const override;
  std::vector<std::string> attributeNames() const override;
  bool applyParams(const Params& merged) override;

  /// The volume the averages divide by: `volume` if given, else the box of the walls.
  Real volume() const;

 private:
  void readParams(const Params& p);
  void update() const;

  std::vector<std::string> walls_;
  Real volume_ = 0;
  bool wallContacts_ = true;
  bool contactPlane_ = true;  ///< wall branch ends at the contact point, else at the wall body
  const Scene* scene_ = nullptr;
  BoxWalls box_;

  struct Values {
    Matrix3r stressSum = Matrix3r::Zero();
    Matrix3r fabric = Matrix3r::Zero();
    long long contacts = 0, wallContacts = 0, particles = 0, rattlers = 0;
    Real coordination = 0, mechanicalCoordination = 0, solidVolume = 0;
  };
  mutable Values v_;
  mutable long long iter_ = -1;
  mutable std::uint64_t version_ = 0;
  mutable std::size_t contactCount_ = 0;
};

}  // namespace sudodem::triaxial

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "BoxWalls.hpp"
#include "ContactStress.hpp"
#include "sudodem/Engine.hpp"

namespace sudodem::triaxial {

/// Packing measures for recorders (YADE's bodyStressTensors/getStress, fabricTensor,
/// avgNumInteractions, porosity): the Love–Weber stress tensor, the fabric tensor, the
/// coordination numbers and the porosity. Computed when read, once per step.
class Micromechanics : public Engine {
 public:
  static constexpr const char* kTypeName = "Micromechanics";
  static constexpr const char* kTypeDoc =
      "Packing measures for recorders: Love-Weber stress tensor, fabric tensor, coordination numbers, porosity.";
  static void declare(Declaration<Micromechanics>& d);

  /// After the parameters are filled (again after a stage's `set`): the box of the walls is
  /// looked up again once the scene is known, and the measures are recomputed when next read.
  void configure() override;
  void setup(Scene& scene) override;
  void run(Scene&) override {}

  /// The volume the averages divide by: `volume` if given, else the box of the walls.
  Real volume() const;

 private:
  struct Values;
  void update() const;
  /// The measures of the current step.
  const Values& values() const;
  /// Love–Weber stress tensor over volume() (NaN without a volume).
  Matrix3r stress() const;

  std::vector<std::string> walls_;
  Real volume_ = 0;
  bool wallContacts_ = true;
  WallBranch wallBranch_ = WallBranch::ContactPlane;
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

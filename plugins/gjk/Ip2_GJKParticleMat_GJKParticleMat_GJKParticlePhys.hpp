// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "GJKParticlePhys.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/LinearContactMat.hpp"

namespace sudodem {

/// SudoDEM's Ip2 rule for GJK particles (sudodem/LinearContactRule.hpp): harmonic-mean
/// stiffnesses and the smaller friction angle, a wall contact takes the wall's material,
/// the larger damping ratios. Typed on the SDK's LinearContactMat, so that it also serves a
/// GJKParticleMat meeting a SuperquadricsMat (mixed scenes); for two SuperquadricsMat the
/// superquadric plugin's own functor is nearer and keeps those contacts.
class Ip2_GJKParticleMat_GJKParticleMat_GJKParticlePhys final
    : public Ip2For<LinearContactMat, LinearContactMat, GJKParticlePhys> {
 public:
  static constexpr const char* kTypeName = "Ip2_GJKParticleMat_GJKParticleMat_GJKParticlePhys";
  static constexpr const char* kTypeDoc =
      "Harmonic-mean stiffnesses and the smaller friction angle; a wall contact takes the wall's material; the "
      "larger damping ratios (any two materials of the linear law: GJKParticleMat, SuperquadricsMat).";
  void go(const Scene& scene, const LinearContactMat& m1, const LinearContactMat& m2, const Contact& c,
          GJKParticlePhys& phys) const override;
};

}  // namespace sudodem

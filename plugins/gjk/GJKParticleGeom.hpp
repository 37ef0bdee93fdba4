// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <stdexcept>

#include "sudodem/ConvexContact.hpp"
#include "sudodem/SurfacePointsGeom.hpp"

namespace sudodem {

/// Geometry of a contact of a GJK particle (SudoDEM's GJKParticleGeom): the SDK's
/// incremental contact frame (ScGeom: normal from body 1 to body 2, the step's kinematics,
/// the frame's rotation) plus the deepest points of the two rounded bodies and what the
/// next step's GJK/EPA search starts from (the last direction and support vertices).
class GJKParticleGeom : public SurfacePointsGeom {
 public:
  static constexpr const char* kTypeName = "GJKParticleGeom";
  using Super = SurfacePointsGeom;

  // point1, point2: the deepest points of the rounded bodies; for a contact patch (a face or
  // an edge on a face, ContactPatch.hpp) the patch's force point moved by half the depth
  // along +normal (body 1) and -normal (body 2).
  convex::WarmStart warm;
  int solverIterations = 0;  ///< GJK + EPA iterations of the last search (0: closed form)
  /// The r.m.s. distance of the touching area from the force point (a face on a face or a
  /// wall, an edge on a face), the arm of the friction against a turn about the normal
  /// (GJKParticleLaw); 0 for a point contact. Set by the functor every step (not state).
  Real twistRadius = 0;

  /// The step's update from a search's answer: points, depth, normal and kinematics
  /// (ScGeom::precompute at the midpoint of the two deepest points).
  void update(const Scene& scene, BodyId id1, BodyId id2, const Vector3r& n, const Vector3r& p1, const Vector3r& p2,
              Real depth, int iterations, bool isNew, bool wall1) {
    setSurfacePoints(scene, id1, id2, n, p1, p2, depth, isNew, wall1);
    solverIterations = iterations;
    twistRadius = 0;
  }

  static constexpr const char* kSimplexKeys1[3] = {"warmSimplex1a", "warmSimplex1b", "warmSimplex1c"};
  static constexpr const char* kSimplexKeys2[3] = {"warmSimplex2a", "warmSimplex2b", "warmSimplex2c"};

  void saveState(nlohmann::json& out) const override {
    SurfacePointsGeom::saveState(out);
    state::put(out, "warmDirection", warm.direction);
    state::put(out, "warmHint1", warm.hint1);
    state::put(out, "warmHint2", warm.hint2);
    state::put(out, "warmSimplexSize", warm.simplexSize);
    for (int k = 0; k < warm.simplexSize; ++k) {
      state::put(out, kSimplexKeys1[k], warm.local1[k]);
      state::put(out, kSimplexKeys2[k], warm.local2[k]);
    }
    state::put(out, "solverIterations", solverIterations);
  }
  void loadState(const nlohmann::json& in) override {
    SurfacePointsGeom::loadState(in);
    state::get(in, "warmDirection", warm.direction);
    state::get(in, "warmHint1", warm.hint1);
    state::get(in, "warmHint2", warm.hint2);
    state::get(in, "warmSimplexSize", warm.simplexSize);
    if (warm.simplexSize < 0 || warm.simplexSize > 3) throw std::runtime_error("state 'warmSimplexSize' out of range");
    for (int k = 0; k < warm.simplexSize; ++k) {
      state::get(in, kSimplexKeys1[k], warm.local1[k]);
      state::get(in, kSimplexKeys2[k], warm.local2[k]);
    }
    state::get(in, "solverIterations", solverIterations);
  }
};

}  // namespace sudodem

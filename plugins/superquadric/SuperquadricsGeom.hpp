// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "sudodem/EpaCache.hpp"
#include "sudodem/StateIO.hpp"
#include "sudodem/SurfacePointsGeom.hpp"

namespace sudodem {

/// Geometry of a contact found by the common-normal search (SudoDEM's SuperquadricsGeom):
/// the SDK's incremental contact frame (ScGeom: normal from body 1 to body 2, kinematics of
/// the step, rotation of the frame) plus the two support points. The normal is also the
/// warm start of the next search.
class SuperquadricsGeom : public SurfacePointsGeom {
 public:
  static constexpr const char* kTypeName = "SuperquadricsGeom";
  using Super = SurfacePointsGeom;

  int solverIterations = 0;
  /// Box-like bodies: EPA's polytope of the last search (CommonNormalSolver::solve's track),
  /// from which the next step's search resumes; empty when there is none.
  convex::EpaCache track;

  void saveState(nlohmann::json& out) const override {
    SurfacePointsGeom::saveState(out);
    state::put(out, "solverIterations", solverIterations);
    // Only box-like contacts have a polytope (checkpoints of other contacts stay as they were).
    if (!track.empty()) {
      out["trackA"] = state::packReals(track.local1);
      out["trackB"] = state::packReals(track.local2);
      state::put(out, "trackVertices", track.local1.size());
      state::put(out, "trackFaceCount", track.faces.size());
      out["trackFaces"] = state::packReals(track.faces);
    }
  }
  void loadState(const nlohmann::json& in) override {
    SurfacePointsGeom::loadState(in);
    state::get(in, "solverIterations", solverIterations);
    track.clear();
    if (!in.contains("trackVertices")) return;
    std::size_t n = 0;
    state::get(in, "trackVertices", n);
    state::unpackReals(in, "trackA", track.local1, n);
    state::unpackReals(in, "trackB", track.local2, n);
    std::vector<std::array<std::uint8_t, 3>> faces;
    std::size_t nf = 0;
    state::get(in, "trackFaceCount", nf);
    state::unpackReals(in, "trackFaces", faces, nf);
    track.faces.resize(nf);
    for (std::size_t k = 0; k < nf; ++k) {
      for (std::size_t m = 0; m < 3; ++m) {
        if (faces[k][m] >= n) throw std::runtime_error("state 'trackFaces' names a vertex that 'trackA' does not have");
        track.faces[k][m] = faces[k][m];
      }
    }
  }
};

}  // namespace sudodem

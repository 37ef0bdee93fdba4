// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <vector>

#include "sudodem/Types.hpp"

namespace sudodem {

/// SudoDEM's random polyhedron, reproducibly: nuclei by random sequential addition in the
/// box [2.5, 7.5]^3 (the first at (5, 5, 5), candidates uniform in the box, accepted at
/// least 0.75 from every nucleus, until 500 candidates in a row fail), then the Voronoi
/// cell of the first nucleus clipped to the box, its vertices scaled componentwise by
/// `extent`. The stream is sudodem::Rng (xoshiro256**) seeded with `seed`, three uniform
/// draws (x, y, z) per candidate; every vertex of the cell is returned (SudoDEM's
/// indexing kept about a third of them).
struct VoronoiCell {
  static constexpr Real kBoxLow = 2.5, kBoxHigh = 7.5, kMinSpacing = 0.75;
  static constexpr int kMaxFailures = 500;

  /// The nuclei of the random sequential addition, the first one first.
  static std::vector<Vector3r> nuclei(std::uint64_t seed);
  /// The vertices of the first nucleus's cell in the box, in box coordinates (unscaled).
  static std::vector<Vector3r> cell(const std::vector<Vector3r>& nuclei);
  /// cell(nuclei(seed)) scaled componentwise by extent.
  static std::vector<Vector3r> randomPolyhedron(const Vector3r& extent, std::uint64_t seed);
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>

#include "sudodem/Declaration.hpp"
#include "sudodem/Generator.hpp"

namespace sudodem {

/// Places one body at every node of a regular lattice (nx × ny × nz nodes), i fastest,
/// then j, then k: layer by layer from the bottom, as SudoDEM's nested loops do.
class Grid final : public Generator {
 public:
  static constexpr const char* kTypeName = "Grid";
  static constexpr const char* kTypeDoc =
      "One body at every node of a regular nx × ny × nz lattice (i fastest, then j, then k); the body template may "
      "use i, j, k and n.";
  static void declare(Declaration<Grid>& d);
  void configure() override;

  void generate(GeneratorContext& ctx) const override;
  long long plannedBodies(int dimension) const override;

  /// Nodes along x, y, z (z is 1 when only [nx, ny] was given).
  const std::array<long long, 3>& counts() const { return counts_; }

 private:
  std::array<long long, 3> counts_{1, 1, 1};
  std::size_t given_ = 3;       ///< how many entries 'counts' had (2 or 3)
  nlohmann::json countsGiven_;  ///< 'counts' as written (checked in configure())
  Vector3r spacing_ = Vector3r::Zero();
  Vector3r origin_ = Vector3r::Zero();
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sudodem/Types.hpp"

namespace sudodem {

/// A uniform grid of cubic cells over the lower corners of the bodies' enlarged boxes
/// (LAMMPS-style binning), for the broad phase of dense scenes, where a one-dimensional
/// sweep compares each body with every body of its slab.
///
/// A body is binned when its box is at most one cell wide along every axis; two binned
/// bodies whose boxes overlap then have lower corners at most one cell apart per axis, so
/// each body's partners are among the occupants of the 27 cells around its own. Bodies
/// with larger or unbounded boxes (walls, a few big grains) are left out and listed in
/// large(); the caller tests them another way.
class CellGrid {
 public:
  /// Bins the bodies of the boxes [lo[i], hi[i]]. The cell size is the largest box among
  /// those at most `sizeRatio` times the median box (the rest are large). Returns false,
  /// and bins nothing, when the grid would need more than maxCells cells (bodies spread
  /// over a region much larger than they fill) or no box has a positive finite size.
  bool build(const std::vector<Vector3r>& lo, const std::vector<Vector3r>& hi, std::size_t maxCells,
             Real sizeRatio = 4);

  bool binned(std::size_t i) const { return cellOf_[i] >= 0; }
  const std::vector<BodyId>& large() const { return large_; }
  Real cellSize() const { return h_; }
  std::size_t numCells() const { return cellStart_.empty() ? 0 : cellStart_.size() - 1; }

  /// The number of body pairs the grid's neighbour search looks at (each pair once),
  /// large bodies not counted: the grid's share of the work of a broad-phase run.
  double candidatePairs() const;

  /// Calls f(j) for every binned body j (i itself included) in the 27 cells around the
  /// cell of the binned body i, in an order that depends only on the bins.
  template <class F>
  void forNeighbours(std::size_t i, F&& f) const {
    const auto c = static_cast<std::size_t>(cellOf_[i]);
    const long long ix = static_cast<long long>(c % dims_[0]);
    const long long iy = static_cast<long long>((c / dims_[0]) % dims_[1]);
    const long long iz = static_cast<long long>(c / (dims_[0] * dims_[1]));
    const long long x0 = ix > 0 ? ix - 1 : 0;
    const long long x1 = ix + 1 < static_cast<long long>(dims_[0]) ? ix + 1 : ix;
    for (long long z = iz - 1; z <= iz + 1; ++z) {
      if (z < 0 || z >= static_cast<long long>(dims_[2])) continue;
      for (long long y = iy - 1; y <= iy + 1; ++y) {
        if (y < 0 || y >= static_cast<long long>(dims_[1])) continue;
        // The three cells along x are consecutive: one run of occupants.
        const auto row =
            static_cast<std::size_t>(dims_[0] * (static_cast<std::size_t>(y) + dims_[1] * static_cast<std::size_t>(z)));
        const std::uint32_t begin = cellStart_[row + static_cast<std::size_t>(x0)];
        const std::uint32_t end = cellStart_[row + static_cast<std::size_t>(x1) + 1];
        for (std::uint32_t k = begin; k < end; ++k) f(static_cast<std::size_t>(cellBodies_[k]));
      }
    }
  }

  /// Calls f(i, j) once for every pair of binned bodies i, j whose boxes overlap, where the
  /// cell of i is one of the cells [first, last): each body's own cell and the 13 cells
  /// after it (a half stencil), scanned in the order of the bins. The boxes are read from
  /// copies in bin order, so the scan streams through memory.
  template <class F>
  void overlappingPairs(std::size_t first, std::size_t last, F&& f) const {
    halfStencil(first, last, [&](std::uint32_t s, std::uint32_t begin, std::uint32_t end) {
      const Real x0 = loX_[s], x1 = hiX_[s], y0 = loY_[s], y1 = hiY_[s], z0 = loZ_[s], z1 = hiZ_[s];
      for (std::uint32_t t = begin; t < end; ++t) {
        if (loX_[t] > x1 || x0 > hiX_[t] || loY_[t] > y1 || y0 > hiY_[t] || loZ_[t] > z1 || z0 > hiZ_[t]) continue;
        f(static_cast<std::size_t>(cellBodies_[s]), static_cast<std::size_t>(cellBodies_[t]));
      }
    });
  }

  /// Copies, in bin order, the centre, reach and fixed flag of every binned body (arrays by
  /// body id) for collectPairs(); after build().
  void bindSpheres(const std::vector<Vector3r>& centre, const std::vector<Real>& reach,
                   const std::vector<std::uint8_t>& fixed);

  /// The key (smaller id << 32 | larger id) of every pair found as by overlappingPairs()
  /// whose bodies are not both fixed and whose spheres (bindSpheres(); an infinite reach
  /// always overlaps) overlap, appended to out in the order of the scan. The tests are
  /// made without a branch, the key stored and kept or not: a pour's pairs pass about one
  /// test in six, at random, and a branch on each cost a misprediction.
  void collectPairs(std::size_t first, std::size_t last, std::vector<std::uint64_t>& out) const;

  /// The same tests of a body that is not binned (box [lo, hi], sphere (centre, reach))
  /// against every binned body whose box may overlap its box: the occupants of the cells
  /// whose lower corners lie within one cell of the box. Keys appended to out.
  void collectPairsWith(BodyId id, const Vector3r& lo, const Vector3r& hi, const Vector3r& centre, Real reach,
                        bool fixed, std::vector<std::uint64_t>& out) const;

  std::size_t memoryBytes() const;

 private:
  /// Calls scan(s, begin, end) for every binned body s of the cells [first, last) (slots in
  /// bin order) and each run of slots [begin, end) of its half stencil: the rest of its own
  /// cell and the 13 cells after it, the bodies the pairs of s with a later body come from.
  template <class Scan>
  void halfStencil(std::size_t first, std::size_t last, Scan&& scan) const {
    const std::size_t dx = dims_[0], dy = dims_[1], dz = dims_[2];
    for (std::size_t c = first; c < last; ++c) {
      const std::uint32_t own0 = cellStart_[c], own1 = cellStart_[c + 1];
      if (own0 == own1) continue;
      const std::size_t x = c % dx, y = (c / dx) % dy, z = c / (dx * dy);
      const std::size_t xa = x > 0 ? x - 1 : 0, xb = x + 1 < dx ? x + 1 : x;
      for (std::uint32_t s = own0; s < own1; ++s) {
        // The rest of this cell and the next one along x (consecutive in bin order).
        scan(s, s + 1, cellStart_[c - x + xb + 1]);
        if (y + 1 < dy) {
          const std::size_t row = dx * ((y + 1) + dy * z);
          scan(s, cellStart_[row + xa], cellStart_[row + xb + 1]);
        }
        if (z + 1 < dz) {
          for (std::size_t yy = y > 0 ? y - 1 : 0; yy <= std::min(y + 1, dy - 1); ++yy) {
            const std::size_t row = dx * (yy + dy * (z + 1));
            scan(s, cellStart_[row + xa], cellStart_[row + xb + 1]);
          }
        }
      }
    }
  }

  Real h_ = 0;
  Vector3r origin_ = Vector3r::Zero();  ///< lower corner of cell 0
  std::size_t dims_[3] = {0, 0, 0};
  std::vector<std::int32_t> cellOf_;      ///< by body id: its cell, -1 if not binned
  std::vector<std::uint32_t> cellStart_;  ///< occupants of cell c: cellBodies_[cellStart_[c] .. cellStart_[c+1])
  std::vector<BodyId> cellBodies_;        ///< binned bodies, by cell, ids ascending within a cell
  std::vector<BodyId> large_;             ///< bodies not binned, ids ascending
  std::vector<Real> loX_, hiX_, loY_, hiY_, loZ_, hiZ_;  ///< boxes of cellBodies_, in bin order
  std::vector<Vector3r> cen_;                            ///< bindSpheres(): centres, in bin order
  std::vector<Real> reach_;                              ///< bindSpheres(): reaches, in bin order
  std::vector<std::uint8_t> fixed_;                      ///< bindSpheres(): fixed flags, in bin order
  std::vector<Real> extent_;                             ///< scratch: box sizes for the median
  std::vector<std::uint32_t> fill_;                      ///< scratch: next free slot per cell
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "sudodem/Types.hpp"

namespace sudodem::convex {

/// EPA's final polytope of one contact, kept for the next step (convex::contact's `cache`):
/// its vertices as pairs of core points in the bodies' own frames (still points of the cores
/// however the bodies moved, so the polytope placed again lies inside their difference) and
/// its triangles. A contact that barely changed resumes EPA from it instead of growing a new
/// polytope from GJK's simplex. Empty: none (a new contact, or the last call did not end by
/// EPA's convergence). Belongs to one pair of cores in one order (body 1, body 2).
struct EpaCache {
  std::vector<Vector3r> local1, local2;            ///< vertex k: points of cores 1 and 2
  std::vector<std::array<std::uint8_t, 3>> faces;  ///< outward (counter-clockwise) triangles
  bool empty() const { return faces.empty(); }
  void clear() {
    local1.clear();
    local2.clear();
    faces.clear();
  }
};

}  // namespace sudodem::convex

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <string>
#include <vector>

#include "sudodem/Scene.hpp"

namespace sudodem::triaxial {

/// The six walls of a cuboid specimen, in SudoDEM's order: x-, x+, y-, y+, z-, z+
/// (left, right, front, back, bottom, top). They are named by body label, or found as the
/// scene's plane bodies (two per axis, the lower one first) — never assumed to be bodies 0-5.
class BoxWalls {
 public:
  static constexpr const char* kNames[6] = {"left (x-)", "right (x+)",  "front (y-)",
                                            "back (y+)", "bottom (z-)", "top (z+)"};

  /// Resolves `labels` (six body labels, or none for the scene's plane bodies). Problems
  /// throw a ParamError at `pointer` (e.g. "/walls") with the nearest valid labels.
  static BoxWalls find(const Scene& scene, const std::vector<std::string>& labels, const std::string& pointer);

  std::array<BodyId, 6> ids{-1, -1, -1, -1, -1, -1};

  bool valid() const { return ids[0] >= 0; }
  /// Position of wall k along its axis (k / 2).
  Real position(const Scene& s, int k) const {
    return s.bodies.pos[static_cast<std::size_t>(ids[static_cast<std::size_t>(k)])][k / 2];
  }
  /// Edge lengths of the box: width (x), depth (y), height (z).
  Vector3r size(const Scene& s) const;
  /// Which of the six walls body `id` is, or -1.
  int indexOf(BodyId id) const {
    for (int k = 0; k < 6; ++k) {
      if (ids[static_cast<std::size_t>(k)] == id) return k;
    }
    return -1;
  }
};

}  // namespace sudodem::triaxial

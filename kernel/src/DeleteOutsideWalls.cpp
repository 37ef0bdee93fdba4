// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/DeleteOutsideWalls.hpp"

#include <limits>

#include "sudodem/Log.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/PlaneShape.hpp"
#include "sudodem/Suggest.hpp"

namespace sudodem {

void DeleteOutsideWalls::declare(Declaration<DeleteOutsideWalls>& d) {
  d.strings("walls", &DeleteOutsideWalls::wallLabels_, {},
            "labels of the wall bodies that span the box; empty: every body with a plane shape (Wall)");
}

std::vector<BodyId> DeleteOutsideWalls::walls(const Scene& scene) const {
  const auto& b = scene.bodies;
  std::vector<BodyId> out;
  if (wallLabels_.empty()) {
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (PlaneShape::is(*b.shape[i])) out.push_back(static_cast<BodyId>(i));
    }
    return out;
  }
  for (const auto& l : wallLabels_) {
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (b.label[i] == l) out.push_back(static_cast<BodyId>(i));
    }
  }
  return out;
}

void DeleteOutsideWalls::check(const Scene& scene) const {
  const auto& b = scene.bodies;
  std::vector<std::string> planeLabels;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (PlaneShape::is(*b.shape[i]) && !b.label[i].empty()) planeLabels.push_back(b.label[i]);
  }
  for (std::size_t k = 0; k < wallLabels_.size(); ++k) {
    const auto& l = wallLabels_[k];
    bool found = false;
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (b.label[i] != l) continue;
      found = true;
      if (!PlaneShape::is(*b.shape[i]))
        throw ParamError("/walls/" + std::to_string(k), "body '" + l + "' is not a wall (its shape is not a plane)");
    }
    if (!found) {
      throw ParamError("/walls/" + std::to_string(k), unknownNameMessage("no body has the label", l, "", planeLabels,
                                                                         "wall labels", "(no wall has a label)"));
    }
  }
  if (wallLabels_.empty() && walls(scene).empty()) throw ParamError("", "the scene has no walls to span a box");
}

void DeleteOutsideWalls::apply(Scene& scene) {
  auto& b = scene.bodies;
  constexpr Real inf = std::numeric_limits<Real>::infinity();
  Vector3r lo = Vector3r::Constant(-inf), hi = Vector3r::Constant(inf);
  int count[3] = {0, 0, 0};
  Vector3r minPos = Vector3r::Constant(inf), maxPos = Vector3r::Constant(-inf);
  std::vector<std::uint8_t> isWall(b.size(), 0);
  const auto ws = walls(scene);
  for (BodyId w : ws) {
    const auto i = static_cast<std::size_t>(w);
    isWall[i] = 1;
    const auto* plane = dynamic_cast<const PlaneShape*>(b.shape[i].get());
    if (plane == nullptr) continue;
    const int a = plane->axis;
    ++count[a];
    minPos[a] = std::min(minPos[a], b.pos[i][a]);
    maxPos[a] = std::max(maxPos[a], b.pos[i][a]);
    if (plane->sense > 0) lo[a] = b.pos[i][a];
    if (plane->sense < 0) hi[a] = b.pos[i][a];
  }
  for (int a = 0; a < 3; ++a) {
    if (count[a] >= 2) {
      lo[a] = minPos[a];
      hi[a] = maxPos[a];
    }
  }
  std::vector<std::uint8_t> remove(b.size(), 0);
  std::size_t n = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (isWall[i] || PlaneShape::is(*b.shape[i])) continue;
    const Vector3r& p = b.pos[i];
    if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) {
      remove[i] = 1;
      ++n;
    }
  }
  lastDeleted_ = n;
  log::info("DeleteOutsideWalls: " + std::to_string(n) + (n == 1 ? " body" : " bodies") + " deleted at step " +
            std::to_string(scene.iter));
  if (n == 0) return;
  const auto newId = b.removeIf(remove);
  scene.contacts.renumber(newId);
  ++scene.bodiesVersion;
}

}  // namespace sudodem

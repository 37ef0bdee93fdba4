// SPDX-License-Identifier: GPL-3.0-or-later
#include "BoxWalls.hpp"

#include <algorithm>

#include "sudodem/ParamError.hpp"
#include "sudodem/PlaneShape.hpp"
#include "sudodem/Suggest.hpp"

namespace sudodem::triaxial {

namespace {

const PlaneShape* planeOf(const Scene& s, std::size_t i) {
  return dynamic_cast<const PlaneShape*>(s.bodies.shape[i].get());
}

std::string describePlanes(const Scene& s) {
  std::string out;
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const PlaneShape* p = planeOf(s, i);
    if (p == nullptr) continue;
    if (!out.empty()) out += ", ";
    out += "body " + std::to_string(i);
    if (!s.bodies.label[i].empty()) out += " '" + s.bodies.label[i] + "'";
    out += " (axis " + std::to_string(p->axis) + ")";
  }
  return out.empty() ? std::string("none") : out;
}

}  // namespace

Vector3r BoxWalls::size(const Scene& s) const {
  return {position(s, 1) - position(s, 0), position(s, 3) - position(s, 2), position(s, 5) - position(s, 4)};
}

BoxWalls BoxWalls::find(const Scene& scene, const std::vector<std::string>& labels, const std::string& pointer) {
  BoxWalls w;
  const auto& b = scene.bodies;
  if (labels.empty()) {
    // Two planes per axis; the one at the smaller coordinate is the "minus" wall.
    std::array<std::vector<std::size_t>, 3> perAxis;
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (const PlaneShape* p = planeOf(scene, i); p != nullptr && p->axis >= 0 && p->axis < 3) {
        perAxis[static_cast<std::size_t>(p->axis)].push_back(i);
      }
    }
    for (int a = 0; a < 3; ++a) {
      auto& v = perAxis[static_cast<std::size_t>(a)];
      if (v.size() != 2) {
        throw ParamError(pointer,
                         "cannot find the box: the scene must have exactly two walls normal to each axis, but "
                         "has " +
                             std::to_string(v.size()) + " normal to axis " + std::to_string(a) +
                             " (walls: " + describePlanes(scene) +
                             "); name the six walls with 'walls': [x-, x+, y-, y+, z-, z+] body labels");
      }
      std::sort(v.begin(), v.end(), [&](std::size_t i, std::size_t j) { return b.pos[i][a] < b.pos[j][a]; });
      w.ids[static_cast<std::size_t>(2 * a)] = static_cast<BodyId>(v[0]);
      w.ids[static_cast<std::size_t>(2 * a + 1)] = static_cast<BodyId>(v[1]);
    }
  } else {
    if (labels.size() != 6) {
      throw ParamError(pointer, "'walls' lists " + std::to_string(labels.size()) +
                                    " labels; it needs six, in the order x-, x+, y-, y+, z-, z+ (left, right, front, "
                                    "back, bottom, top), or none to find the box's walls by axis and position");
    }
    std::vector<std::string> known;
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (!b.label[i].empty() && planeOf(scene, i) != nullptr) known.push_back(b.label[i]);
    }
    for (std::size_t k = 0; k < 6; ++k) {
      const std::string& l = labels[k];
      const std::string at = pointer + "/" + std::to_string(k);
      std::size_t found = b.size();
      for (std::size_t i = 0; i < b.size(); ++i) {
        if (b.label[i] == l) {
          found = i;
          break;
        }
      }
      if (found == b.size()) {
        throw ParamError(
            at, unknownNameMessage("no body is labelled", l, std::string(" (wanted the ") + kNames[k] + " wall)", known,
                                   "labelled walls", "(no wall has a label)"));
      }
      const PlaneShape* p = planeOf(scene, found);
      if (p == nullptr) throw ParamError(at, "body '" + l + "' is not a wall (it must be a Wall normal to the axis)");
      const int axis = static_cast<int>(k / 2);
      if (p->axis != axis) {
        throw ParamError(at, "wall '" + l + "' is normal to axis " + std::to_string(p->axis) + ", but entry " +
                                 std::to_string(k) + " (the " + kNames[k] + " wall) must be normal to axis " +
                                 std::to_string(axis));
      }
      w.ids[k] = static_cast<BodyId>(found);
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (!(w.position(scene, 2 * a + 1) > w.position(scene, 2 * a))) {
      throw ParamError(pointer, std::string("the ") + kNames[2 * a + 1] + " wall must lie above the " + kNames[2 * a] +
                                    " wall along axis " + std::to_string(a));
    }
  }
  return w;
}

}  // namespace sudodem::triaxial

// SPDX-License-Identifier: GPL-3.0-or-later
#include "Wall.hpp"

namespace sudodem {

Wall::Wall(const Params& p) : PlaneShape(p) {
  axis = static_cast<int>(p.integer("axis"));
  sense = static_cast<int>(p.integer("sense"));
}

Schema Wall::schema() {
  Schema s = Component::baseSchema();
  s.integer("axis", 0, "axis of the wall's normal: 0 = x, 1 = y, 2 = z").range(0, 2);
  s.integer("sense", 0, "side that interacts: +1 the positive side, -1 the negative side, 0 both").range(-1, 1);
  return s;
}

}  // namespace sudodem

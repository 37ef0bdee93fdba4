// SPDX-License-Identifier: GPL-3.0-or-later
#include "Law2_ScGeom_FrictPhys_CundallStrack.hpp"

namespace sudodem {

bool Law2_ScGeom_FrictPhys_CundallStrack::go(const Scene& scene, ScGeom& g, FrictPhys& p, Contact& c) const {
  return step(scene, g, p, c);
}

}  // namespace sudodem

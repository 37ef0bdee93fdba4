// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <nlohmann/json.hpp>

namespace sudodem::test {

/// The engine list every sphere test uses: reset, broad phase, contacts, integrator.
inline nlohmann::json sphereEngines(double damping, const nlohmann::json& gravity, const nlohmann::json& law,
                                    double verletDist = 1e-4) {
  return nlohmann::json::array({
      {{"type", "ForceResetter"}},
      {{"type", "InsertionSortCollider"}, {"verletDist", verletDist}},
      {{"type", "InteractionLoop"}, {"laws", nlohmann::json::array({law})}},
      {{"type", "NewtonIntegrator"}, {"label", "newton"}, {"damping", damping}, {"gravity", gravity}},
  });
}

}  // namespace sudodem::test

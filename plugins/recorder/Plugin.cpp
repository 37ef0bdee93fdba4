// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"

#include "Recorder.hpp"

void registerTypes(sudodem::Registrar& reg) {
  reg.component<sudodem::Recorder>(
      sudodem::Kind::Engine, "Recorder",
      "Writes a text table, one row each time it runs: step, time, body state, contact forces, counts and "
      "attributes of labelled engines.");
}

SUDODEM_PLUGIN("Recorder: text time series of body, contact and engine data", registerTypes)

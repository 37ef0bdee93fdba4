// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"
#include "sudodem/Registrar.hpp"

#include "Recorder.hpp"

void registerTypes(sudodem::Registrar& reg) { reg.add<sudodem::Recorder>(); }

SUDODEM_PLUGIN("Recorder: text time series of body, contact and engine data", registerTypes)

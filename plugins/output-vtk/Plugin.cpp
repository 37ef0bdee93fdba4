// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"
#include "sudodem/Registrar.hpp"

#include "VTKRecorder.hpp"

void registerTypes(sudodem::Registrar& reg) { reg.add<sudodem::VTKRecorder>(); }

SUDODEM_PLUGIN("VTK output: particles, true surfaces, walls and contacts as VTK XML series for ParaView", registerTypes)

// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/Plugin.hpp"

#include "CompressionEngine.hpp"
#include "Micromechanics.hpp"
#include "sudodem/Registrar.hpp"

namespace {

void registerTypes(sudodem::Registrar& reg) {
  reg.add<sudodem::triaxial::CompressionEngine>();
  reg.add<sudodem::triaxial::Micromechanics>();
}

}  // namespace

SUDODEM_PLUGIN("Triaxial tests: CompressionEngine (consolidation and shear) and Micromechanics", registerTypes)

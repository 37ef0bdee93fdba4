// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/LinearContactPhys.hpp"

namespace sudodem {

/// SudoDEM's SuperellipsePhys: the SDK's LinearContactPhys under its own name, so that
/// SuperellipseLaw is the law of the contacts
/// Ip2_SuperellipseMat_SuperellipseMat_SuperellipsePhys makes.
class SuperellipsePhys : public LinearContactPhys {
 public:
  static constexpr const char* kTypeName = "SuperellipsePhys";
  using Super = LinearContactPhys;
};

}  // namespace sudodem

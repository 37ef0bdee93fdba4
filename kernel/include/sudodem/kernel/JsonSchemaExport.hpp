// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "sudodem/kernel/Registry.hpp"

namespace sudodem {

/// A JSON Schema (draft 2020-12) of the scene format with every registered component, for
/// editors and the generated reference docs.
nlohmann::json sceneJsonSchema(const Registry& registry);

/// Plain-text description of one type (sudodem-run --describe).
std::string describeType(const TypeInfo& t);

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sudodem/Generator.hpp"

namespace sudodem {

/// Engines that add bodies while the scene runs (through Scene::insertion) also derive from
/// this. Before step 0 the kernel builds one body from each template they name, with the
/// variables given, and removes it again: the template is checked with the scene (problems
/// reported at the engine's pointer), and the dispatch tables cover its shape and material
/// although the scene may start without any such body.
class BodySource {
 public:
  struct Template {
    std::string pointer;                    ///< where the template is in the engine's parameters ("/body")
    const nlohmann::json* body = nullptr;   ///< the template (owned by the engine)
    GeneratorContext::Variables variables;  ///< the variables its expressions may use, with sample values
  };

  BodySource() = default;
  BodySource(const BodySource&) = default;
  BodySource& operator=(const BodySource&) = default;
  virtual ~BodySource() = default;

  virtual std::vector<Template> bodyTemplates() const = 0;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sudodem/InsertionContext.hpp"
#include "sudodem/Scene.hpp"
#include "sudodem/kernel/ComponentFactory.hpp"
#include "sudodem/kernel/Diagnostics.hpp"
#include "sudodem/kernel/Expression.hpp"
#include "sudodem/kernel/Registry.hpp"

namespace sudodem {

/// The kernel's InsertionContext: body templates built into a running scene by the same
/// code (BodyBuilder) that builds the scene's generators, with a factory, diagnostics and
/// expression evaluator of its own that outlive the loader. The expressions see the
/// scene's variables as the loader resolved them.
class RuntimeInsertion final : public InsertionContext {
 public:
  RuntimeInsertion(const Registry& registry, Scene& scene, const Expression& variables,
                   std::map<std::string, int> materialLabels);

  std::unique_ptr<GeneratorContext> open(const nlohmann::json& bodyTemplate, const std::string& pointer,
                                         Rng& rng) override;

 private:
  Scene& scene_;
  Diagnostics diag_;
  Expression expr_;
  ComponentFactory factory_;
  std::map<std::string, int> labels_;
  std::vector<std::string> shapeNames_;
};

}  // namespace sudodem

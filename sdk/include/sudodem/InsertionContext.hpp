// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "sudodem/Generator.hpp"
#include "sudodem/Rng.hpp"

namespace sudodem {

/// What the kernel offers engines that add bodies while the scene runs (Scene::insertion):
/// the body templates of the scene's generators ("body": shape, material, pos, ori, vel,
/// ... with expressions), evaluated at run time.
class InsertionContext {
 public:
  InsertionContext() = default;
  InsertionContext(const InsertionContext&) = delete;
  InsertionContext& operator=(const InsertionContext&) = delete;
  virtual ~InsertionContext() = default;

  /// A generator context over `bodyTemplate` that adds bodies to the running scene: each
  /// emit() evaluates the template anew (the scene's variables and the emit's variables in
  /// scope), gives the body its dispatch index and bumps Scene::bodiesVersion. Random
  /// expressions (uniform(), randomOrientation()) draw from `rng`, the engine's own stream,
  /// so that insertion does not depend on anything else that draws random numbers.
  /// `pointer` locates the template in the engine's parameters ("/body"); a template that
  /// cannot be built throws ParamError at pointer + the key's pointer. The context must not
  /// outlive the scene, the template or the stream.
  virtual std::unique_ptr<GeneratorContext> open(const nlohmann::json& bodyTemplate, const std::string& pointer,
                                                 Rng& rng) = 0;
};

}  // namespace sudodem

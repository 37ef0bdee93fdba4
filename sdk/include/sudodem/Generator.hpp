// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sudodem/Component.hpp"
#include "sudodem/Rng.hpp"
#include "sudodem/Types.hpp"

namespace sudodem {

/// What a generator may do: place bodies built from the scene's body template.
class GeneratorContext {
 public:
  GeneratorContext() = default;
  GeneratorContext(const GeneratorContext&) = delete;
  GeneratorContext& operator=(const GeneratorContext&) = delete;
  virtual ~GeneratorContext() = default;

  using Variables = std::vector<std::pair<std::string, double>>;
  /// Builds one body from the template, evaluated with `vars` (e.g. i, j, k), and adds
  /// `offset` to its position. Returns the new body's id.
  virtual BodyId emit(const Vector3r& offset, const Variables& vars) = 0;
  /// Radius of a sphere around the centre that holds the body just emitted.
  virtual double lastBoundingRadius() const = 0;
  /// Removes the last emitted body (for rejection sampling).
  virtual void retractLast() = 0;
  virtual Rng& rng() = 0;
  virtual int dimension() const = 0;
};

class Generator : public Component {
 public:
  using Component::Component;
  virtual void generate(GeneratorContext& ctx) const = 0;
  /// How many bodies generate() will make in a scene of `dimension`, from the parameters
  /// alone (configure() has run; no body is built): the kernel refuses a scene too large
  /// for the memory (sudodem-run --max-memory) before generating it. -1: cannot tell
  /// without generating (the scene is then not checked up front).
  virtual long long plannedBodies(int dimension) const {
    (void)dimension;
    return -1;
  }
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "sudodem/BodyStore.hpp"
#include "sudodem/ContactContainer.hpp"
#include "sudodem/Material.hpp"
#include "sudodem/Types.hpp"

namespace sudodem {

class Engine;
class BoundFunctor;
class InsertionContext;

/// The whole simulated state. Engines and functors read and write it; the kernel owns it.
class Scene {
 public:
  Real dt = 0;
  Real time = 0;
  long long iter = 0;  ///< 0-based index of the step being executed
  int dimension = 3;
  std::uint64_t seed = 0;
  int threads = 1;

  BodyStore bodies;
  ContactContainer contacts;
  std::vector<std::shared_ptr<Material>> materials;
  std::vector<std::shared_ptr<Engine>> engines;

  /// Bo1 functor for each shape type (filled by the kernel before step 0).
  std::vector<const BoundFunctor*> boundFunctors;

  /// Incremented whenever bodies are added or removed, so colliders know to rebuild.
  std::uint64_t bodiesVersion = 0;

  /// Builds bodies from scene-format templates while the scene runs (engines that insert
  /// bodies); set by the kernel for the scene's lifetime, null in a scene it did not load.
  InsertionContext* insertion = nullptr;

  std::filesystem::path outputDir;
  std::filesystem::path sceneFile;

  /// Events raised by engines ("triax.consolidated"); stages wait for them.
  std::set<std::string> events;
  void raise(const std::string& event) { events.insert(event); }

  /// An engine may end the run early (as SudoDEM's O.pause()).
  bool stopRequested = false;

  Engine* findEngine(const std::string& label) const;
  const Material& materialOf(BodyId id) const {
    return *materials[static_cast<std::size_t>(bodies.material[static_cast<std::size_t>(id)])];
  }
};

}  // namespace sudodem

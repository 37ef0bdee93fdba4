// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sudodem/Engine.hpp"

namespace sudodem {

class Dispatcher;

/// Narrow phase, contact physics and laws for every contact, then the per-body force
/// gather in contact order (deterministic for any thread count).
class InteractionLoop : public Engine {
 public:
  explicit InteractionLoop(const Params& p);
  static Schema schema();

  void setDispatcher(const Dispatcher* d) { dispatcher_ = d; }
  void run(Scene& scene) override;
  bool attribute(std::string_view name, double& out) const override;
  std::vector<std::string> attributeNames() const override { return {"realContacts", "potentialContacts"}; }

 private:
  const Dispatcher* dispatcher_ = nullptr;
  std::size_t real_ = 0, potential_ = 0;
};

}  // namespace sudodem

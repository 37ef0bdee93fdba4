// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

#include "sudodem/Action.hpp"
#include "sudodem/Declaration.hpp"

namespace sudodem {

/// The action "SetFriction": gives a material a new friction angle and updates every
/// existing contact that involves it, by asking the contact's Ip2 functor for the new
/// values (so each plugin's rule applies: the smaller angle of the two materials, or the
/// wall's for superquadric-wall contacts). New contacts take it from the material.
class SetFriction : public Action {
 public:
  static constexpr const char* kTypeName = "SetFriction";
  static constexpr const char* kTypeDoc =
      "Gives a material a new friction angle and updates the friction of the existing contacts that involve it.";
  static void declare(Declaration<SetFriction>& d);
  void check(const Scene& scene) const override;
  void apply(Scene& scene) override;

  /// How many contacts the last apply() updated.
  std::size_t lastUpdated() const { return lastUpdated_; }

 private:
  int findMaterial(const Scene& scene) const;
  std::string material_;
  Real frictionAngle_ = 0;
  std::size_t lastUpdated_ = 0;
};

}  // namespace sudodem

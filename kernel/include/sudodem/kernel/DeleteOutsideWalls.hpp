// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "sudodem/Action.hpp"
#include "sudodem/Declaration.hpp"

namespace sudodem {

/// The action "DeleteOutsideWalls": removes the bodies whose centre lies outside the box
/// the walls span (the seed's del_balls). Walls are the bodies with a plane shape, or the
/// ones named in `walls`. Along an axis with two or more walls the box runs from the
/// lowest to the highest; with one wall, its `sense` says which side is inside. Walls are
/// never removed; removing bodies renumbers the others and drops their contacts.
class DeleteOutsideWalls : public Action {
 public:
  static constexpr const char* kTypeName = "DeleteOutsideWalls";
  static constexpr const char* kTypeDoc =
      "Removes the bodies whose centre lies outside the box spanned by the walls (all plane-shaped bodies, or the "
      "labelled ones), with their contacts.";
  static void declare(Declaration<DeleteOutsideWalls>& d);
  void check(const Scene& scene) const override;
  void apply(Scene& scene) override;

  /// How many bodies the last apply() removed.
  std::size_t lastDeleted() const { return lastDeleted_; }

 private:
  std::vector<BodyId> walls(const Scene& scene) const;
  std::vector<std::string> wallLabels_;
  std::size_t lastDeleted_ = 0;
};

}  // namespace sudodem

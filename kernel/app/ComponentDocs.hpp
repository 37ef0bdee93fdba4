// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sudodem/kernel/Registry.hpp"

namespace sudodem {

/// The generated parts of docs/components: one block per page (kind, plugin, dispatch,
/// registered doc, parameter table) and the index table of README.md, each between fixed
/// markers so the hand-written text around them survives regeneration. Reads only the
/// registry's TypeInfo and Schema, never plugin source.
class ComponentDocs {
 public:
  explicit ComponentDocs(const Registry& registry) : registry_(registry) {}

  /// The generated block of one type's page, markers included.
  std::string typeBlock(const TypeInfo& t) const;
  /// The generated index table of README.md, markers included.
  std::string indexBlock() const;

  /// Writes or updates dir/<Type>.md for every registered type and dir/README.md,
  /// replacing only the generated blocks; returns the pages whose content changed.
  std::vector<std::string> update(const std::filesystem::path& dir) const;
  /// One entry per page whose block differs from the registry (with a diff excerpt), per
  /// registered type without a page, and per page naming no registered type.
  std::vector<std::string> check(const std::filesystem::path& dir) const;

 private:
  /// The pages and the blocks they must hold, keyed by file name.
  std::vector<std::pair<std::string, std::string>> expectedBlocks() const;

  const Registry& registry_;
};

}  // namespace sudodem

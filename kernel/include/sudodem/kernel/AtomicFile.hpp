// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <string_view>

namespace sudodem {

/// Writes `content` to `path` through a temporary file in the same directory and a rename,
/// so readers see either the old file or the whole new one. Throws std::runtime_error.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

}  // namespace sudodem

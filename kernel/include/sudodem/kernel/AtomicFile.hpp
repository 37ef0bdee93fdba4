// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>

namespace sudodem {

/// A file written through the temporary `<path>.tmp.<pid>` in the same directory and renamed
/// onto `path` by commit(), so readers see either the old file or the whole new one. Destroyed
/// without commit() (an exception while writing) it removes the temporary. A writer killed
/// before it could clean up leaves its temporary behind: opening an AtomicFile removes such
/// leftovers (see removeStaleTemporaries). Errors throw std::runtime_error naming `path`.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(const void* data, std::size_t n);
  /// Overwrites bytes already written (a header completed at the end).
  void writeAt(const void* data, std::size_t n, std::uint64_t offset);
  /// Flushes to disk and renames the temporary onto the target.
  void commit();
  /// Renames the temporary onto the target without waiting for the disk: readers still
  /// see the old or the whole new file, but a crash of the machine (not of the process)
  /// may leave the new one empty. For frequent outputs a resumed run writes again (VTK
  /// steps), where a flush each time would cost more than writing them.
  void commitUnsynced();

  /// Removes `<name>.tmp.<pid>` files next to `target` whose process no longer exists, for
  /// every `<name>` with the extension of `target` (so `ckpt-{iter}` checkpoints clean up
  /// each other's leftovers), or exactly `target`'s name when it has no extension.
  static void removeStaleTemporaries(const std::filesystem::path& target);

 private:
  [[noreturn]] void fail(const std::string& what, int err);
  std::filesystem::path path_, tmp_;
  int fd_ = -1;
};

/// Writes `content` to `path` through an AtomicFile (`synced`: commit(), else commitUnsynced()).
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);
void writeFileAtomically(const std::filesystem::path& path, std::string_view content, bool synced);

}  // namespace sudodem

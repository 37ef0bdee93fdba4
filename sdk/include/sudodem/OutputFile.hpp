// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace sudodem {

/// A data file an engine writes rows to (recorders, the triaxial engine's data file), with
/// what every such file needs: a header line, appends that reach the file at once (a run
/// that is killed keeps every row written so far), checkpoint-resume truncation, and errors
/// that name the writer, the path and the operating system's reason. Implemented in
/// libsudodem_core, which every plugin links.
///
/// A checkpoint stores length(); the resumed run calls resume() with it, which cuts off the
/// rows written after the checkpoint (they are written again), so no row is lost or doubled.
class OutputFile {
 public:
  enum class Mode { Truncate, Append };

  /// `owner` starts every error message ("Recorder: cannot open ..."); empty: no prefix.
  explicit OutputFile(std::string owner = {});
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&& other) noexcept;

  /// `file` as given by the user: a relative path resolves under the scene's output
  /// directory (unless that is empty).
  static std::filesystem::path resolve(const std::filesystem::path& file, const std::filesystem::path& outputDir);

  /// Opens `path` for appending, creating missing parent directories; Truncate empties it
  /// first. `header` (without its newline) becomes the first line if the file is empty.
  void open(const std::filesystem::path& path, Mode mode, std::string_view header = {});
  /// Continues a file from a checkpoint: cuts it back to `length` bytes and appends. The
  /// file must exist and be at least that long, else the rows before the checkpoint are gone
  /// and the resumed output could not equal an uninterrupted run's: an error. `header` is
  /// written as in open() if nothing is left.
  void resume(const std::filesystem::path& path, long long length, std::string_view header = {});
  /// Appends `text`; it is in the file (visible to any reader) when this returns.
  void write(std::string_view text);
  /// Closes the file; an error (e.g. a full disk reported late) is thrown, not lost.
  /// Nothing happens if it is not open. path() and length() keep their values.
  void close();

  bool isOpen() const { return fd_ >= 0; }
  /// The file written (or last written).
  const std::filesystem::path& path() const { return path_; }
  /// Bytes in the file after the last write: what a checkpoint stores for resume().
  long long length() const { return length_; }

  /// Replaces the whole file at `path` with `content` atomically (a temporary file and a
  /// rename): for files an engine rewrites, which a reader must never see half written.
  void replace(const std::filesystem::path& path, std::string_view content) const;
  /// As replace(), but `synced` false does not wait for the disk: a reader still never sees
  /// a half-written file, a crash of the machine may leave it empty (AtomicFile.hpp). For
  /// large, frequent outputs that a resumed run writes again (VTK steps).
  void replace(const std::filesystem::path& path, std::string_view content, bool synced) const;

 private:
  /// Throws std::runtime_error with `message` after the owner's name.
  [[noreturn]] void fail(const std::string& message) const;
  void writeAll(std::string_view text);

  std::string owner_;
  std::filesystem::path path_;
  int fd_ = -1;
  long long length_ = 0;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/OutputFile.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "sudodem/kernel/AtomicFile.hpp"

namespace sudodem {

namespace fs = std::filesystem;

namespace {

std::string reason(int err) { return err != 0 ? std::strerror(err) : "unknown error"; }

std::string quoted(const fs::path& p) {
  // Appended piecewise: GCC 12 reports a false -Wrestrict for "'" + std::string&&.
  std::string s(1, '\'');
  s += p.string();
  s += '\'';
  return s;
}

}  // namespace

OutputFile::OutputFile(std::string owner) : owner_(std::move(owner)) {}

OutputFile::~OutputFile() {
  // Errors of a close during unwinding or cleanup cannot be reported; close() reports them.
  if (fd_ >= 0) ::close(fd_);
}

OutputFile::OutputFile(OutputFile&& other) noexcept
    : owner_(std::move(other.owner_)),
      path_(std::move(other.path_)),
      fd_(std::exchange(other.fd_, -1)),
      length_(other.length_) {}

OutputFile& OutputFile::operator=(OutputFile&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    owner_ = std::move(other.owner_);
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    length_ = other.length_;
  }
  return *this;
}

fs::path OutputFile::resolve(const fs::path& file, const fs::path& outputDir) {
  if (file.is_relative() && !outputDir.empty()) return outputDir / file;
  return file;
}

void OutputFile::fail(const std::string& message) const {
  throw std::runtime_error((owner_.empty() ? std::string() : owner_ + ": ") + message);
}

void OutputFile::open(const fs::path& path, Mode mode, std::string_view header) {
  close();
  path_ = path;
  length_ = 0;
  if (path.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);  // a failure shows up as open's error below
  }
  const int flags = O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (mode == Mode::Truncate ? O_TRUNC : 0);
  fd_ = ::open(path.c_str(), flags, 0666);
  struct stat st {};
  if (fd_ < 0 || ::fstat(fd_, &st) != 0) {
    const int err = errno;
    if (fd_ >= 0) ::close(std::exchange(fd_, -1));
    fail("cannot open " + quoted(path) + " for writing: " + reason(err));
  }
  length_ = static_cast<long long>(st.st_size);
  if (length_ == 0 && !header.empty()) {
    std::string line(header);
    line += '\n';
    write(line);
  }
}

void OutputFile::resume(const fs::path& path, long long length, std::string_view header) {
  close();
  path_ = path;
  length_ = 0;
  if (length < 0) fail("cannot resume " + quoted(path) + ": the checkpoint gives a negative length of earlier output");
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec || static_cast<long long>(size) < length) {
    fail("cannot resume " + quoted(path) + ": the checkpoint expects " + std::to_string(length) +
         " bytes of earlier output, the file " + (ec ? std::string("is missing") : "has " + std::to_string(size)) +
         " (resume into the run's output directory, or copy its files into --out)");
  }
  fs::resize_file(path, static_cast<std::uintmax_t>(length), ec);
  if (ec) fail("cannot cut " + quoted(path) + " back: " + ec.message());
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) {
    const int err = errno;
    fail("cannot open " + quoted(path) + " for appending: " + reason(err));
  }
  length_ = length;
  if (length_ == 0 && !header.empty()) {
    std::string line(header);
    line += '\n';
    write(line);
  }
}

void OutputFile::write(std::string_view text) {
  if (fd_ < 0) {
    throw std::logic_error((owner_.empty() ? std::string() : owner_ + ": ") + "write to " + quoted(path_) +
                           " while it is not open");
  }
  writeAll(text);
  length_ += static_cast<long long>(text.size());
}

void OutputFile::writeAll(std::string_view text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      // A write of 0 bytes to a regular file means no room is left.
      const int err = n < 0 ? errno : ENOSPC;
      fail("cannot write to " + quoted(path_) + ": " + reason(err));
    }
    done += static_cast<std::size_t>(n);
  }
}

void OutputFile::close() {
  if (fd_ < 0) return;
  const int fd = std::exchange(fd_, -1);
  // After EINTR the descriptor is closed anyway on Linux; retrying could close another file.
  if (::close(fd) != 0 && errno != EINTR) {
    const int err = errno;
    fail("cannot close " + quoted(path_) + ": " + reason(err));
  }
}

void OutputFile::replace(const fs::path& path, std::string_view content) const { replace(path, content, true); }

void OutputFile::replace(const fs::path& path, std::string_view content, bool synced) const {
  try {
    writeFileAtomically(path, content, synced);
  } catch (const std::runtime_error& e) {
    if (owner_.empty()) throw;
    throw std::runtime_error(owner_ + ": " + e.what());
  }
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "ObservableWriter.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "ObservablesRecorder.hpp"

namespace sudodem {

using nlohmann::json;

ObservableWriter::ObservableWriter(const std::filesystem::path& file) : file_(file) {
  temp_ = file;
  temp_ += ".partial-" + std::to_string(::getpid());
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + temp_.string() + ": " + std::strerror(errno));
}

ObservableWriter::ObservableWriter(int fd) : fd_(fd) {}

ObservableWriter::~ObservableWriter() {
  if (!temp_.empty() && !ended_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void ObservableWriter::header(json h) {
  h["fields"] = ObservablesRecorder::fieldDescriptions();
  if (fd_ >= 0) {
    record(kHeader, h.dump());
    return;
  }
  // The document's keys in a fixed order, with the samples (and the step count, known only
  // at the end) last.
  out_ << "{\n \"sudodem-observables\": 1";
  for (const char* k : {"scene", "provenance", "components", "fields"}) {
    if (h.contains(k)) out_ << ",\n \"" << k << "\": " << h[k].dump();
  }
  out_ << ",\n \"samples\": [";
}

void ObservableWriter::sample(const ObservableSample& s) {
  if (fd_ >= 0) {
    buffer_.clear();
    s.encode(buffer_);
    record(kSample, buffer_);
    return;
  }
  out_ << (firstSample_ ? "\n  " : ",\n  ") << s.toJson().dump();
  firstSample_ = false;
}

void ObservableWriter::end(long long steps) {
  if (fd_ >= 0) {
    record(kEnd, json({{"steps", steps}}).dump());
    ended_ = true;
    return;
  }
  out_ << "\n ],\n \"steps\": " << steps << "\n}\n";
  out_.close();
  if (!out_) throw std::runtime_error("cannot write " + temp_.string() + " (disk full?)");
  std::error_code ec;
  std::filesystem::rename(temp_, file_, ec);
  if (ec) throw std::runtime_error("cannot rename " + temp_.string() + " to " + file_.string() + ": " + ec.message());
  ended_ = true;
}

void ObservableWriter::record(char type, const std::string& payload) {
  char head[1 + sizeof(std::uint64_t)];
  head[0] = type;
  const auto n = static_cast<std::uint64_t>(payload.size());
  std::memcpy(head + 1, &n, sizeof(n));
  writeAll(head, sizeof(head));
  writeAll(payload.data(), payload.size());
}

void ObservableWriter::writeAll(const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t w = ::write(fd_, data, size);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("cannot write the observables to file descriptor ") + std::to_string(fd_) +
                               ": " + std::strerror(errno));
    }
    data += w;
    size -= static_cast<std::size_t>(w);
  }
}

}  // namespace sudodem

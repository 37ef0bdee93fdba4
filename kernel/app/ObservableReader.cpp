// SPDX-License-Identifier: GPL-3.0-or-later
#include "ObservableReader.hpp"

#include "sudodem/kernel/JsonReader.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>

#include "ObservableWriter.hpp"

namespace sudodem {

namespace {
// No sample of a scene that fits in memory comes near this; a larger length is garbage.
constexpr std::uint64_t kMaxPayload = std::uint64_t{1} << 36;
}  // namespace

bool ObservableReader::readExactly(char* out, std::size_t n, std::size_t& got) {
  got = 0;
  while (got < n) {
    if (pos_ == len_) {
      pos_ = len_ = 0;
      // A large payload goes straight to its destination, not through the buffer.
      char* dst = n - got >= buf_.size() ? out + got : buf_.data();
      const std::size_t room = dst == buf_.data() ? buf_.size() : n - got;
      ssize_t r;
      do {
        r = ::read(fd_, dst, room);
      } while (r < 0 && errno == EINTR);
      if (r <= 0) {
        if (r < 0) error_ = std::string("read error: ") + std::strerror(errno);
        return false;
      }
      if (dst != buf_.data()) {
        got += static_cast<std::size_t>(r);
        continue;
      }
      len_ = static_cast<std::size_t>(r);
    }
    const std::size_t take = std::min(n - got, len_ - pos_);
    std::memcpy(out + got, buf_.data() + pos_, take);
    pos_ += take;
    got += take;
  }
  return true;
}

ObservableReader::Record ObservableReader::next() {
  char head[1 + sizeof(std::uint64_t)];
  std::size_t got = 0;
  if (!readExactly(head, sizeof(head), got)) {
    if (got == 0 && error_.empty()) return Record::Eof;
    if (error_.empty()) error_ = "the stream ends inside a record header";
    return Record::Broken;
  }
  std::uint64_t n = 0;
  std::memcpy(&n, head + 1, sizeof(n));
  const char type = head[0];
  if ((type != ObservableWriter::kHeader && type != ObservableWriter::kSample && type != ObservableWriter::kEnd) ||
      n > kMaxPayload) {
    error_ = "not an observables record (type byte " + std::to_string(static_cast<unsigned char>(type)) + ")";
    return Record::Broken;
  }
  payload_.resize(static_cast<std::size_t>(n));
  if (!readExactly(payload_.data(), payload_.size(), got)) {
    if (error_.empty()) error_ = "the stream ends inside a record";
    return Record::Broken;
  }
  if (type == ObservableWriter::kSample) {
    if (!sample_.decode(payload_.data(), payload_.size())) {
      error_ = "a malformed sample record";
      return Record::Broken;
    }
    return Record::Sample;
  }
  // The stream comes from a child that may be broken: the limited parser, so that a
  // record nested too deep or with a number beyond a double is an error, not a crash.
  try {
    doc_ = JsonReader::parse(payload_, "record");
  } catch (const std::exception& e) {
    error_ = std::string("a malformed record: ") + e.what();
    return Record::Broken;
  }
  return type == ObservableWriter::kHeader ? Record::Header : Record::End;
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ObservableSample.hpp"

namespace sudodem {

/// Reads the records ObservableWriter writes to a file descriptor, one at a time, holding
/// only the current one.
class ObservableReader {
 public:
  enum class Record {
    Header,  ///< document(): scene, provenance, components, fields
    Sample,  ///< sample()
    End,     ///< document(): {"steps": N}
    Eof,     ///< the writer closed the stream between records (before End: it stopped early)
    Broken   ///< a truncated or malformed record; error() says what
  };

  explicit ObservableReader(int fd) : fd_(fd) {}

  Record next();
  const nlohmann::json& document() const { return doc_; }
  const ObservableSample& sample() const { return sample_; }
  const std::string& error() const { return error_; }

 private:
  /// Reads exactly `n` bytes into `out`; false at end of stream (`got` says how many came).
  bool readExactly(char* out, std::size_t n, std::size_t& got);

  int fd_;
  std::vector<char> buf_ = std::vector<char>(std::size_t{1} << 20);
  std::size_t pos_ = 0, len_ = 0;
  std::string payload_;
  nlohmann::json doc_;
  ObservableSample sample_;
  std::string error_;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ObservableSample.hpp"

namespace sudodem {

/// Sends a run's observables out as they are sampled, so that neither sudodem-run nor
/// sudodem-compare holds a run's history:
///  - to a file: the JSON document of --dump-observables, written into a temporary file
///    beside it and renamed at end() (a failed run leaves no half document);
///  - to a file descriptor: the records ObservableReader reads (sudodem-compare's pipe):
///    each is a type byte ('H' header, 'S' sample, 'E' end), a 64-bit payload length and the
///    payload (JSON text for 'H' and 'E', ObservableSample::encode for 'S').
class ObservableWriter {
 public:
  explicit ObservableWriter(const std::filesystem::path& file);
  explicit ObservableWriter(int fd);
  ~ObservableWriter();
  ObservableWriter(const ObservableWriter&) = delete;
  ObservableWriter& operator=(const ObservableWriter&) = delete;

  /// Before the first sample: {"scene", "provenance", "components"}; "fields" is added.
  void header(nlohmann::json h);
  void sample(const ObservableSample& s);
  /// After the last sample; `steps` is the number of steps run.
  void end(long long steps);

  /// The type bytes of the records.
  static constexpr char kHeader = 'H', kSample = 'S', kEnd = 'E';

 private:
  void record(char type, const std::string& payload);
  void writeAll(const char* data, std::size_t size);

  std::filesystem::path file_, temp_;
  std::ofstream out_;
  int fd_ = -1;
  bool firstSample_ = true, ended_ = false;
  std::string buffer_;
};

}  // namespace sudodem

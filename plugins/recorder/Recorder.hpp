// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sudodem/OutputFile.hpp"
#include "sudodem/PeriodicEngine.hpp"

namespace sudodem {

/// Writes one row of numbers to a text file each time it runs: step, time, body state,
/// contact forces, counts and attributes of other engines (SudoDEM's recorder/plot data).
class Recorder final : public PeriodicEngine {
 public:
  static constexpr const char* kTypeName = "Recorder";
  static constexpr const char* kTypeDoc =
      "Writes a text table, one row each time it runs: step, time, body state, contact forces, counts and attributes "
      "of labelled engines.";
  static void declare(Declaration<Recorder>& d);
  Recorder();
  ~Recorder() override;
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;
  /// Checks the parameters and parses the columns.
  void configure() override;

  void setup(Scene& scene) override;
  void run(Scene& scene) override;
  void finish(Scene& scene) override;
  /// The periodic counters, the rows written and the file's length: on resume the file is
  /// cut back to that length and appended to, so no row is lost or written twice.
  void saveState(nlohmann::json& out) const override;
  void loadState(const nlohmann::json& in) override;

  /// Number of values in a row (whole vectors count as 3, orientations as 4).
  std::size_t columnCount() const { return columns_.size(); }
  /// The file written (resolved against the scene's output directory in setup()).
  const std::filesystem::path& path() const { return path_; }
  long long rowsWritten() const { return rows_; }

  /// Appends `value` as the recorder writes it: the shortest text that reads back as the
  /// same double when precision is 0, else that many significant digits; -0 is written 0.
  static void appendNumber(std::string& out, double value, int precision);

 private:
  enum class Source : std::uint8_t {
    Iter,
    Time,
    CountBodies,
    CountContacts,
    BodyVector,
    BodyOri,
    BodyMass,
    ContactDepth,
    ContactVector,
    EngineAttribute
  };
  enum class ContactField : std::uint8_t { Normal, Point, NormalForce, ShearForce };

  /// One value of a row, resolved once so that writing a row parses nothing.
  struct Column {
    Source source = Source::Iter;
    std::uint8_t component = 0;  ///< x, y, z = 0, 1, 2; for orientations w, x, y, z = 0..3
    ContactField field = ContactField::Normal;
    std::vector<Vector3r> BodyStore::*vector = nullptr;
    BodyId a = -1, b = -1;
    std::size_t spec = 0;  ///< index into the 'columns' parameter
    const Engine* engine = nullptr;
    std::string attribute;  ///< for EngineAttribute: the attribute name (after setup)
  };

  /// Parses columns_[...] from one entry of 'columns'; returns an error message or "".
  std::string parseColumn(const std::string& spec, std::size_t index);

  std::string file_;
  std::string header_;
  std::vector<std::string> specs_;
  std::string separator_ = " ";
  int precision_ = 0;
  bool append_ = false;
  std::vector<Column> columns_;
  std::filesystem::path path_;
  OutputFile out_{"Recorder"};
  std::string row_;
  long long rows_ = 0;
  long long resumeBytes_ = -1;  ///< from loadState(): the length to cut the file back to
};

}  // namespace sudodem

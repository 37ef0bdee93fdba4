// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sudodem {

/// |a - b| <= atol + rtol |ref| for every value of a field.
struct Tolerance {
  double rtol = 1e-9;
  double atol = 0;
};

/// Compares two observables documents (sudodem-run --dump-observables) field by field.
class ObservableComparison {
 public:
  /// The fields sudodem-compare knows, in report order.
  static const std::vector<std::string>& fieldNames();

  struct FieldReport {
    std::string field;
    std::size_t values = 0;
    double maxAbs = 0, meanAbs = 0, maxRel = 0;
    /// Where the value furthest beyond (or closest to) its tolerance is.
    long long step = -1;
    long long body = -1;  ///< -1 for scene-wide fields
    int component = -1;   ///< -1 for scalars
    double refValue = 0, testValue = 0, tolerance = 0;
    double worstRatio = 0;  ///< |a-b| / tolerance at that place (inf if the tolerance is 0)
    bool identical = true;  ///< every value bit for bit
    bool pass = true;
  };

  struct Report {
    std::vector<FieldReport> fields;
    /// Differences of shape rather than value: body counts, missing samples.
    std::vector<std::string> structural;
    bool pass() const;
    std::size_t failedFields() const;
  };

  /// Tolerances: "default" plus per-field entries, each {"rtol": x, "atol": y}.
  explicit ObservableComparison(std::map<std::string, Tolerance> tolerances) : tol_(std::move(tolerances)) {}

  Report compare(const nlohmann::json& reference, const nlohmann::json& test) const;

  /// A tolerance per field for a reference: rtol as given, atol = `atolScale` times the
  /// largest magnitude of that field over the run (so that values that are zero up to
  /// round-off in the reference do not need a relative match).
  static std::map<std::string, Tolerance> defaultTolerances(const nlohmann::json& reference, double rtol = 1e-9,
                                                            double atolScale = 1e-9);

  static nlohmann::json toJson(const std::map<std::string, Tolerance>& t);

  /// A printable table of the report.
  static std::string format(const Report& r);

 private:
  Tolerance toleranceFor(const std::string& field) const;
  std::map<std::string, Tolerance> tol_;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "ObservableSample.hpp"

namespace sudodem {

/// |a - b| <= atol + rtol |ref| for every value of a field, where
/// atol = `atol` + `atolScale` times the largest |ref| of the field over the whole run
/// (known only when the run has ended; the comparison keeps what it needs to decide then).
struct Tolerance {
  double rtol = 1e-9;
  double atol = 0;
  double atolScale = 0;
};

/// Compares two runs' observables sample by sample, as they are produced: it keeps a
/// running summary per field (counts, largest differences, the places that can still turn
/// out worst, the steps where the field can first be beyond its tolerance), never the
/// samples, so its memory does not grow with the number of bodies times samples.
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
    /// The first sampled step at which some value is beyond tolerance (-1: none).
    long long firstBeyond = -1;
    bool identical = true;  ///< every value bit for bit
    bool pass = true;
  };

  struct Report {
    std::vector<FieldReport> fields;
    /// Differences of shape rather than value: body counts, missing samples.
    std::vector<std::string> structural;
    /// The tolerance each field was judged with, atolScale resolved into atol.
    std::map<std::string, Tolerance> tolerances;
    std::size_t samples = 0;  ///< steps sampled by both runs
    bool pass() const;
    std::size_t failedFields() const;
  };

  /// Tolerances: "default" plus per-field entries.
  explicit ObservableComparison(std::map<std::string, Tolerance> tolerances);

  /// The samples of one step of both runs (`reference` decides the relative tolerance).
  void add(const ObservableSample& reference, const ObservableSample& test);
  /// A step sampled by only one of the runs.
  void onlyInReference(long long step);
  void onlyInTest(long long step);
  /// Only the scale of the reference (for the tolerances of a reference being written).
  void addScale(const ObservableSample& reference);

  /// The summary of everything added so far.
  Report report() const;

  /// Two whole documents {"samples": [...]} (small ones: tests, short runs).
  Report compare(const nlohmann::json& reference, const nlohmann::json& test);

  /// rtol as given, atol = `atolScale` times the largest magnitude of that field over the
  /// reference run (so that values that are zero up to round-off in the reference do not
  /// need a relative match); a count ("contacts") is exact.
  static std::map<std::string, Tolerance> defaultTolerances(double rtol = 1e-9, double atolScale = 1e-9);

  /// {field: {"rtol", "atol"}} of resolved tolerances.
  static nlohmann::json toJson(const std::map<std::string, Tolerance>& t);

  /// A printable table of the report.
  static std::string format(const Report& r);

 private:
  /// A compared value that may still be the worst one.
  struct Place {
    long long step;
    long long body;
    int component;
    double ref, test, err, mag;
    std::uint64_t seq;
  };
  struct Field {
    std::string name;
    Tolerance tol;
    std::size_t values = 0;
    double sum = 0, maxAbs = 0, maxRel = 0, scale = 0;
    bool identical = true, structural = false;
    /// Largest err - rtol |ref| (+inf for a non-finite difference): beyond iff > atol.
    double maxExcess = -std::numeric_limits<double>::infinity();
    bool anyValue = false;
    /// Steps whose largest excess exceeds every earlier step's: the first step beyond
    /// tolerance is one of them, whatever atol turns out to be.
    std::vector<std::pair<long long, double>> records;
    /// Places no other place is worse than for every atol (err and err/|ref| both largest),
    /// by increasing err; the worst place at the final atol is one of them.
    std::vector<Place> front;
    /// The first place with a non-finite difference, and the first with a difference
    /// where rtol |ref| is 0: beyond every tolerance, or beyond an atol that ends up 0.
    bool haveInfinite = false, haveUntolerated = false;
    Place infinite{}, untolerated{};
  };

  static void consider(Field& f, const Place& p, double rtol);
  Tolerance toleranceFor(const std::string& field) const;

  std::map<std::string, Tolerance> tol_;
  std::vector<Field> fields_;
  std::vector<long long> missing_, extra_;
  std::size_t missingCount_ = 0, extraCount_ = 0;
  std::vector<std::string> structural_;
  std::size_t structuralCount_ = 0;
  std::uint64_t seq_ = 0;
  std::size_t samples_ = 0;
};

}  // namespace sudodem

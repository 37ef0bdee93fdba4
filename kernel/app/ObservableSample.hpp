// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sudodem {

/// What sudodem-compare compares at one step: per-body state and forces (flattened, 3 or 4
/// values per body) and scene-wide values. Plain numbers, so that a comparison holds two
/// samples and never a run's history.
struct ObservableSample {
  long long step = 0;
  double time = 0;
  double contacts = 0;
  double kineticEnergy = 0;
  std::array<double, 9> stress{};
  std::vector<double> pos, ori, vel, angVel, force, torque;

  std::size_t bodies() const { return pos.size() / 3; }

  /// The values of a field (a name of ObservableComparison::fieldNames()) and how many
  /// belong to one body (0 for a scene-wide field).
  struct View {
    const double* data;
    std::size_t size;
    int perBody;
  };
  View field(const std::string& name) const;

  /// {"step", "time", "bodies", "pos": [[x,y,z], ...], ..., "stress": [9 values]}.
  nlohmann::json toJson() const;
  /// The inverse of toJson(); InputError naming `file` and the JSON pointer of the sample
  /// (`pointer`) if a field is missing or malformed.
  static ObservableSample fromJson(const nlohmann::json& j, const std::string& file, const std::string& pointer);

  /// A compact binary form (native byte order: writer and reader are one machine).
  void encode(std::string& out) const;
  /// False if `size` bytes are not one encoded sample.
  bool decode(const char* data, std::size_t size);
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sudodem/Types.hpp"

namespace sudodem {

/// Reads the VTK XML unstructured grids the output-vtk plugin writes (appended raw data,
/// optionally zlib-compressed in blocks with UInt32 or UInt64 headers; see
/// docs/visualisation.md): enough to draw a step again without a VTK library.
class VtuReader {
 public:
  struct Array {
    int components = 1;
    std::vector<double> values;
  };
  std::vector<Vector3r> points;
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<int> types;
  std::map<std::string, Array> pointData, cellData;

  /// InputError (naming the file) when the file is not such a grid.
  static VtuReader read(const std::string& file);
};

}  // namespace sudodem

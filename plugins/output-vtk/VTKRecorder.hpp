// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sudodem/OutputFile.hpp"
#include "sudodem/PeriodicEngine.hpp"
#include "sudodem/SurfaceMesh.hpp"

#include "VtuFile.hpp"

namespace sudodem {

class Shape;

/// Writes the scene for ParaView each time it runs: VTK XML files (.vtu, zlib-compressed
/// raw binary, VtuFile.hpp) of the particles as points, their true surfaces, the walls as
/// rectangles and the contact network, each kind collected in a .pvd series
/// (docs/visualisation.md).
class VTKRecorder final : public PeriodicEngine {
 public:
  static constexpr const char* kTypeName = "VTKRecorder";
  static constexpr const char* kTypeDoc =
      "Writes VTK XML files for ParaView each time it runs: particles as points with their state, the true "
      "particle surfaces (tessellated from each shape), walls as rectangles sized to the packing, the contact "
      "network as lines with forces; each kind is a .pvd time series.";
  static void declare(Declaration<VTKRecorder>& d);
  VTKRecorder();
  ~VTKRecorder() override;
  VTKRecorder(const VTKRecorder&) = delete;
  VTKRecorder& operator=(const VTKRecorder&) = delete;

  void configure() override;
  void setup(Scene& scene) override;
  void run(Scene& scene) override;
  /// The periodic counters and the series written so far: a resumed run rewrites each
  /// .pvd with the steps up to the checkpoint and appends, so no step is missing or doubled.
  void saveState(nlohmann::json& out) const override;
  void loadState(const nlohmann::json& in) override;

  enum Kind : int { Particles, Surfaces, Walls, Contacts, KindCount };
  static const char* kindName(int k);
  /// The .pvd of a kind and the file of a kind at a step (after setup()).
  std::filesystem::path seriesPath(int kind) const;
  std::filesystem::path stepPath(int kind, long long iter) const;
  long long filesWritten() const { return files_; }

 private:
  struct Entry {
    long long iter;
    double time;
  };
  std::string particles(const Scene& s);
  std::string surfaces(const Scene& s);
  std::string walls(const Scene& s);
  std::string contacts(const Scene& s);
  void writeSeries(int kind) const;
  /// What the files show of a shape in its body frame, made once per shape (a shape does
  /// not change while it lives; the cache holds it, so its address is never reused for
  /// another while cached).
  struct ShapeInfo {
    SurfaceMesh mesh;  ///< empty for shapes that are not convex
    Vector3r halfExtents = Vector3r::Zero();
  };
  const ShapeInfo& infoOf(const std::shared_ptr<Shape>& shape);

  std::string fileBase_ = "vtk/sudodem";
  std::vector<std::string> what_;
  int resolution_ = SurfaceMesh::kDefaultResolution;
  int compression_ = 1;
  int pointsLevel_ = 0;  ///< the surfaces' points: zlib level (0 stored)
  bool float64_ = false;
  bool want_[KindCount] = {};
  std::filesystem::path base_;
  std::vector<Entry> entries_;
  OutputFile out_{"VTKRecorder"};
  std::map<std::shared_ptr<Shape>, ShapeInfo> shapes_;
  /// The surfaces' cells and cell data, compressed once for the bodies' shapes and
  /// materials they were made for: from step to step only the points move, and compressing
  /// the rest again was most of the cost of an output.
  struct SurfaceCells {
    std::vector<std::shared_ptr<Shape>> shapes;  ///< per body (held: no address is reused)
    std::vector<int> materials;
    std::size_t count = 0;
    VtuFile::CompressedCells cells;
    std::string id, material;
  };
  SurfaceCells surfaceCells_;
  long long files_ = 0;
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sudodem/Types.hpp"

namespace sudodem {

/// One VTK XML unstructured grid (.vtu, the format of docs/visualisation.md): points, cells
/// and named arrays on either, written as raw appended binary, each array zlib-compressed
/// in blocks (VTK's vtkZLibDataCompressor layout with UInt64 headers), so that ParaView and
/// any VTK XML reader read it without a VTK library on our side.
class VtuFile {
 public:
  /// VTK cell types used here.
  enum CellType : std::uint8_t { Vertex = 1, Line = 3, Triangle = 5, Quad = 9 };

  /// `compressionLevel`: zlib's 1 (fastest) .. 9 (smallest); `float64`: reals as Float64
  /// (else Float32).
  VtuFile(int compressionLevel, bool float64) : level_(compressionLevel), float64_(float64) {}

  /// `level`: the zlib level for this array if >= 0 (0: stored, for the many coordinates of
  /// surfaces, which compress by a tenth at a cost greater than the rest of the output).
  void setPoints(const std::vector<Vector3r>& points, int level = -1);
  /// Cells of one type with `nodes` points each, `connectivity` holding their point indices.
  void addCells(CellType type, int nodes, const std::vector<std::int32_t>& connectivity);

  void pointData(const std::string& name, const std::vector<std::int32_t>& values) { add(point_, name, values); }
  void pointData(const std::string& name, const std::vector<Real>& values, int components = 1) {
    addReal(point_, name, values, components);
  }
  void cellData(const std::string& name, const std::vector<std::int32_t>& values) { add(cell_, name, values); }
  void cellData(const std::string& name, const std::vector<Real>& values, int components = 1) {
    addReal(cell_, name, values, components);
  }

  /// An array's bytes as the file holds them (the VTK zlib block layout): for arrays that do
  /// not change between files, compressed once (a surface mesh's cells).
  static std::string compress(const void* bytes, std::size_t size, int level);
  struct CompressedCells {
    std::string connectivity, offsets, types;
  };
  static CompressedCells compressCells(const std::vector<std::int32_t>& connectivity,
                                       const std::vector<std::int32_t>& offsets, const std::vector<std::uint8_t>& types,
                                       int level);
  /// The cells as compressed before, instead of addCells(); `cells` must outlive str().
  void setCompressedCells(std::size_t count, const CompressedCells& cells);
  /// An Int32 cell array compressed before.
  void cellDataCompressed(const std::string& name, const std::string& blob);

  /// The whole file (call once: it adds the cell arrays).
  std::string str();

 private:
  struct Array {
    std::string name, type;
    int components = 1;
    std::size_t offset = 0;  ///< into appended_
  };
  void add(std::vector<Array>& to, const std::string& name, const std::vector<std::int32_t>& values);
  void addReal(std::vector<Array>& to, const std::string& name, const std::vector<Real>& values, int components);
  /// Compresses `bytes` into appended_ and returns its offset there.
  std::size_t append(const void* bytes, std::size_t size);
  std::size_t appendCompressed(const std::string& blob);
  std::string arrayTag(const Array& a) const;

  int level_;
  bool float64_;
  std::size_t nPoints_ = 0, nCells_ = 0;
  std::vector<Array> point_, cell_;
  Array points_;
  bool havePoints_ = false;
  std::vector<std::int32_t> connectivity_, offsets_;
  std::vector<std::uint8_t> types_;
  const CompressedCells* compressedCells_ = nullptr;
  std::string appended_;
};

}  // namespace sudodem

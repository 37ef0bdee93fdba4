// SPDX-License-Identifier: GPL-3.0-or-later
#include "VtuFile.hpp"

#include <zlib.h>

#include <algorithm>
#include <stdexcept>

namespace sudodem {

namespace {

/// Blocks are compressed separately (the VTK layout); a larger block costs readers nothing
/// and saves headers.
constexpr std::size_t kBlock = std::size_t(1) << 20;

void putU64(std::string& out, std::uint64_t v) {
  char b[8];
  for (int i = 0; i < 8; ++i) b[i] = static_cast<char>((v >> (8 * i)) & 0xff);  // little endian
  out.append(b, 8);
}

}  // namespace

std::string VtuFile::compress(const void* bytes, std::size_t size, int level) {
  std::string out;
  const std::size_t blocks = (size + kBlock - 1) / kBlock;
  // Header: block count, block size, size of the last block if partial (0 if full), then
  // each compressed block's size (filled in below).
  putU64(out, blocks);
  putU64(out, kBlock);
  putU64(out, size % kBlock);
  const std::size_t sizesAt = out.size();
  for (std::size_t b = 0; b < blocks; ++b) putU64(out, 0);
  const auto* p = static_cast<const Bytef*>(bytes);
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t n = std::min(kBlock, size - b * kBlock);
    uLongf bound = compressBound(static_cast<uLong>(n));
    const std::size_t at = out.size();
    out.resize(at + bound);
    if (compress2(reinterpret_cast<Bytef*>(out.data() + at), &bound, p + b * kBlock, static_cast<uLong>(n), level) !=
        Z_OK) {
      throw std::runtime_error("VTKRecorder: zlib failed to compress an array");
    }
    out.resize(at + bound);
    std::string sz;
    putU64(sz, bound);
    out.replace(sizesAt + 8 * b, 8, sz);
  }
  return out;
}

std::size_t VtuFile::append(const void* bytes, std::size_t size) {
  return appendCompressed(compress(bytes, size, level_));
}

std::size_t VtuFile::appendCompressed(const std::string& blob) {
  const std::size_t offset = appended_.size();
  appended_ += blob;
  return offset;
}

void VtuFile::setCompressedCells(std::size_t count, const CompressedCells& cells) {
  nCells_ = count;
  compressedCells_ = &cells;
}

VtuFile::CompressedCells VtuFile::compressCells(const std::vector<std::int32_t>& connectivity,
                                                const std::vector<std::int32_t>& offsets,
                                                const std::vector<std::uint8_t>& types, int level) {
  return {compress(connectivity.data(), connectivity.size() * sizeof(std::int32_t), level),
          compress(offsets.data(), offsets.size() * sizeof(std::int32_t), level),
          compress(types.data(), types.size(), level)};
}

void VtuFile::cellDataCompressed(const std::string& name, const std::string& blob) {
  cell_.push_back({name, "Int32", 1, appendCompressed(blob)});
}

void VtuFile::setPoints(const std::vector<Vector3r>& points, int level) {
  nPoints_ = points.size();
  const int keep = level_;
  if (level >= 0) level_ = level;
  std::vector<Real> flat;
  flat.reserve(3 * points.size());
  for (const auto& p : points) flat.insert(flat.end(), {p.x(), p.y(), p.z()});
  std::vector<Array> tmp;
  addReal(tmp, "Points", flat, 3);
  level_ = keep;
  points_ = tmp.front();
  havePoints_ = true;
}

void VtuFile::addCells(CellType type, int nodes, const std::vector<std::int32_t>& connectivity) {
  const std::size_t n = connectivity.size() / static_cast<std::size_t>(nodes);
  std::int32_t last = offsets_.empty() ? 0 : offsets_.back();
  for (std::size_t i = 0; i < n; ++i) {
    last += nodes;
    offsets_.push_back(last);
    types_.push_back(type);
  }
  connectivity_.insert(connectivity_.end(), connectivity.begin(), connectivity.end());
  nCells_ += n;
}

void VtuFile::add(std::vector<Array>& to, const std::string& name, const std::vector<std::int32_t>& values) {
  to.push_back({name, "Int32", 1, append(values.data(), values.size() * sizeof(std::int32_t))});
}

void VtuFile::addReal(std::vector<Array>& to, const std::string& name, const std::vector<Real>& values,
                      int components) {
  if (float64_) {
    to.push_back({name, "Float64", components, append(values.data(), values.size() * sizeof(double))});
    return;
  }
  std::vector<float> f(values.begin(), values.end());
  to.push_back({name, "Float32", components, append(f.data(), f.size() * sizeof(float))});
}

std::string VtuFile::arrayTag(const Array& a) const {
  return "<DataArray type=\"" + a.type + "\" Name=\"" + a.name + "\" NumberOfComponents=\"" +
         std::to_string(a.components) + "\" format=\"appended\" offset=\"" + std::to_string(a.offset) + "\"/>\n";
}

std::string VtuFile::str() {
  if (!havePoints_) throw std::logic_error("VtuFile::str() without points");
  // The cell arrays go last, once every cell is known.
  std::vector<Array> cells;
  if (compressedCells_ != nullptr) {
    cells.push_back({"connectivity", "Int32", 1, appendCompressed(compressedCells_->connectivity)});
    cells.push_back({"offsets", "Int32", 1, appendCompressed(compressedCells_->offsets)});
    cells.push_back({"types", "UInt8", 1, appendCompressed(compressedCells_->types)});
  } else {
    cells.push_back(
        {"connectivity", "Int32", 1, append(connectivity_.data(), connectivity_.size() * sizeof(std::int32_t))});
    cells.push_back({"offsets", "Int32", 1, append(offsets_.data(), offsets_.size() * sizeof(std::int32_t))});
    cells.push_back({"types", "UInt8", 1, append(types_.data(), types_.size())});
  }
  std::string x =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"" +
      std::to_string(nPoints_) + "\" NumberOfCells=\"" + std::to_string(nCells_) + "\">\n<PointData>\n";
  for (const auto& a : point_) x += arrayTag(a);
  x += "</PointData>\n<CellData>\n";
  for (const auto& a : cell_) x += arrayTag(a);
  x += "</CellData>\n<Points>\n" + arrayTag(points_) + "</Points>\n<Cells>\n";
  for (const auto& a : cells) x += arrayTag(a);
  x += "</Cells>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
  x += appended_;
  // The newline before the closing tag ends the binary data for readers that look for it.
  x += "\n</AppendedData>\n</VTKFile>\n";
  return x;
}

}  // namespace sudodem

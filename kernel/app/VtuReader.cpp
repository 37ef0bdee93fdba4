// SPDX-License-Identifier: GPL-3.0-or-later
#include "VtuReader.hpp"

#include <zlib.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "sudodem/kernel/Diagnostics.hpp"

namespace sudodem {

namespace {

std::string attr(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto at = tag.find(key);
  if (at == std::string::npos) return "";
  const auto start = at + key.size();
  return tag.substr(start, tag.find('"', start) - start);
}

std::size_t typeSize(const std::string& t) {
  if (t == "Float64" || t == "Int64" || t == "UInt64") return 8;
  if (t == "Float32" || t == "Int32" || t == "UInt32") return 4;
  if (t == "Int16" || t == "UInt16") return 2;
  if (t == "Int8" || t == "UInt8") return 1;
  return 0;
}

/// One value of type T from unaligned bytes.
template <class T>
T load(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

double valueAt(const char* p, const std::string& t) {
  // Little endian files on a little endian machine (the writer's byte_order).
  if (t == "Float64") return load<double>(p);
  if (t == "Float32") return static_cast<double>(load<float>(p));
  if (t == "Int64") return static_cast<double>(load<std::int64_t>(p));
  if (t == "UInt64") return static_cast<double>(load<std::uint64_t>(p));
  if (t == "Int32") return load<std::int32_t>(p);
  if (t == "UInt32") return load<std::uint32_t>(p);
  if (t == "Int16") return load<std::int16_t>(p);
  if (t == "UInt16") return load<std::uint16_t>(p);
  if (t == "Int8") return load<std::int8_t>(p);
  return load<std::uint8_t>(p);
}

struct Layout {
  bool compressed = false;
  std::size_t headerBytes = 8;
};

/// The bytes of one appended array at `offset` into the data after '_'.
std::string arrayBytes(const std::string& data, std::size_t offset, const Layout& lay, const std::string& file) {
  auto bad = [&](const std::string& why) { return InputError(file, "", "not a readable VTK file: " + why); };
  auto header = [&](std::size_t at) -> std::uint64_t {
    if (at + lay.headerBytes > data.size()) throw bad("an array runs past the end of the file");
    return lay.headerBytes == 8 ? load<std::uint64_t>(data.data() + at) : load<std::uint32_t>(data.data() + at);
  };
  if (!lay.compressed) {
    const std::uint64_t n = header(offset);
    if (offset + lay.headerBytes + n > data.size()) throw bad("an array runs past the end of the file");
    return data.substr(offset + lay.headerBytes, n);
  }
  const std::uint64_t blocks = header(offset), blockSize = header(offset + lay.headerBytes),
                      lastSize = header(offset + 2 * lay.headerBytes);
  std::size_t at = offset + 3 * lay.headerBytes + blocks * lay.headerBytes;
  std::string out;
  for (std::uint64_t k = 0; k < blocks; ++k) {
    const std::uint64_t csize = header(offset + (3 + k) * lay.headerBytes);
    const std::uint64_t usize = (k + 1 == blocks && lastSize != 0) ? lastSize : blockSize;
    if (at + csize > data.size()) throw bad("a compressed block runs past the end of the file");
    std::string block(usize, '\0');
    uLongf len = static_cast<uLongf>(usize);
    if (uncompress(reinterpret_cast<Bytef*>(block.data()), &len, reinterpret_cast<const Bytef*>(data.data() + at),
                   static_cast<uLong>(csize)) != Z_OK ||
        len != usize) {
      throw bad("a compressed block does not inflate");
    }
    out += block;
    at += csize;
  }
  return out;
}

}  // namespace

VtuReader VtuReader::read(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "", "cannot read the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  auto bad = [&](const std::string& why) { return InputError(file, "", "not a readable VTK file: " + why); };
  if (text.find("<VTKFile") == std::string::npos || text.find("UnstructuredGrid") == std::string::npos) {
    throw bad("no <VTKFile type=\"UnstructuredGrid\"> (output-vtk writes .vtu files of that type)");
  }
  const auto vtkTag = text.substr(text.find("<VTKFile"), text.find('>', text.find("<VTKFile")) - text.find("<VTKFile"));
  Layout lay;
  lay.compressed = attr(vtkTag, "compressor") == "vtkZLibDataCompressor";
  lay.headerBytes = attr(vtkTag, "header_type") == "UInt32" ? 4 : 8;
  const auto appended = text.find("<AppendedData");
  if (appended == std::string::npos) throw bad("no appended data (only the appended raw layout is read)");
  const auto underscore = text.find('_', text.find('>', appended));
  if (underscore == std::string::npos) throw bad("no '_' before the appended data");
  const std::string data = text.substr(underscore + 1);
  const std::string xml = text.substr(0, appended);

  VtuReader r;
  enum Section { None, PointData, CellData, Points, Cells } section = None;
  std::size_t at = 0;
  while ((at = xml.find('<', at)) != std::string::npos) {
    const auto end = xml.find('>', at);
    if (end == std::string::npos) break;
    const std::string tag = xml.substr(at, end - at);
    at = end;
    if (tag.rfind("<PointData", 0) == 0) section = PointData;
    if (tag.rfind("<CellData", 0) == 0) section = CellData;
    if (tag.rfind("<Points", 0) == 0) section = Points;
    if (tag.rfind("<Cells", 0) == 0) section = Cells;
    if (tag.rfind("</", 0) == 0) section = None;
    if (tag.rfind("<DataArray", 0) != 0) continue;
    const std::string type = attr(tag, "type"), name = attr(tag, "Name"), format = attr(tag, "format");
    if (format != "appended") throw bad("array '" + name + "' is not appended data");
    const std::size_t size = typeSize(type);
    if (size == 0) throw bad("array '" + name + "' has the unknown type '" + type + "'");
    const std::string comps = attr(tag, "NumberOfComponents");
    Array a;
    a.components = comps.empty() ? 1 : std::stoi(comps);
    const std::string bytes = arrayBytes(data, std::stoull(attr(tag, "offset")), lay, file);
    for (std::size_t k = 0; k + size <= bytes.size(); k += size) a.values.push_back(valueAt(bytes.data() + k, type));
    if (section == Points) {
      if (a.components != 3) throw bad("points with " + std::to_string(a.components) + " components");
      for (std::size_t k = 0; k + 2 < a.values.size(); k += 3)
        r.points.emplace_back(a.values[k], a.values[k + 1], a.values[k + 2]);
    } else if (section == Cells) {
      if (name == "connectivity") r.connectivity.assign(a.values.begin(), a.values.end());
      if (name == "offsets") r.offsets.assign(a.values.begin(), a.values.end());
      if (name == "types") r.types.assign(a.values.begin(), a.values.end());
    } else if (section == PointData) {
      r.pointData[name] = std::move(a);
    } else if (section == CellData) {
      r.cellData[name] = std::move(a);
    }
  }
  for (const auto c : r.connectivity) {
    if (c < 0 || static_cast<std::size_t>(c) >= r.points.size()) throw bad("a cell names a point it does not have");
  }
  return r;
}

}  // namespace sudodem

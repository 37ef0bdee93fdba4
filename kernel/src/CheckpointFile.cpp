// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/CheckpointFile.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <unordered_map>

#include "sudodem/Abi.hpp"
#include "sudodem/Engine.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/Log.hpp"
#include "sudodem/Shape.hpp"
#include "sudodem/kernel/AtomicFile.hpp"
#include "sudodem/kernel/ComponentFactory.hpp"
#include "sudodem/kernel/Diagnostics.hpp"
#include "sudodem/kernel/JsonReader.hpp"
#include "sudodem/kernel/Simulation.hpp"

namespace sudodem {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

static_assert(std::endian::native == std::endian::little, "checkpoints store little-endian values");
static_assert(sizeof(Vector3r) == 24 && sizeof(Quaternionr) == 32 && sizeof(int) == 4 && sizeof(BodyId) == 4);

// "SDCK", then CR LF SUB LF as in PNG: a file mangled by a text transfer fails the magic.
constexpr char kMagic[8] = {'S', 'D', 'C', 'K', '\r', '\n', '\x1a', '\n'};
constexpr std::uint32_t kChunkSize = 1u << 20;
constexpr std::uint32_t kMaxChunkSize = 16u << 20;
constexpr std::size_t kChunkHeader = 12;
constexpr std::uint32_t kStoredFlag = 0x80000000u;
// Deflate never shrinks data by more than about 1032:1: a larger claim is not a real file.
constexpr std::uint64_t kMaxInflation = 1032;

// The body arrays in stream order: raw little-endian values, one element per body. The
// label bytes (concatenated, lengths in "labelLength") and the contact records follow.
struct ArraySpec {
  const char* name;
  std::size_t elem;
};
constexpr ArraySpec kBodyArrays[] = {{"shape", 4},    {"material", 4}, {"pos", 24},        {"vel", 24},
                                     {"angVel", 24},  {"angMom", 24},  {"force", 24},      {"torque", 24},
                                     {"inertia", 24}, {"ori", 32},     {"mass", 8},        {"aabbMin", 24},
                                     {"aabbMax", 24}, {"color", 24},   {"blockedDOFs", 1}, {"labelLength", 4}};
constexpr std::size_t bytesPerBody() {
  std::size_t n = 0;
  for (const auto& a : kBodyArrays) n += a.elem;
  return n;
}
// id1, id2, iterMadeReal, hint[3], flags
constexpr std::size_t kContactFixed = 4 + 4 + 8 + 6 + 1;
constexpr std::uint8_t kResolved = 1, kHasGeom = 2, kHasPhys = 4;

std::uint32_t crcOf(std::uint32_t crc, const void* data, std::size_t n) {
  const auto* p = static_cast<const Bytef*>(data);
  while (n > 0) {
    const auto chunk = static_cast<uInt>(std::min<std::size_t>(n, 1u << 30));
    crc = static_cast<std::uint32_t>(crc32(crc, p, chunk));
    p += chunk;
    n -= chunk;
  }
  return crc;
}

template <class T>
void putLE(char* at, T v) {
  std::memcpy(at, &v, sizeof v);
}
template <class T>
T getLE(const void* at) {
  T v;
  std::memcpy(static_cast<void*>(&v), at, sizeof v);
  return v;
}
template <class T>
void appendLE(std::string& out, T v) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  out.append(b, sizeof v);
}

[[noreturn]] void damaged(const std::string& file, const std::string& why) {
  throw InputError(file, "", "the checkpoint is damaged (" + why + ")");
}

/// The parameters a component was built with, with the values its members hold now (its
/// declaration reads them), so that a checkpoint restores what the run was using.
json currentParameters(const Component& c) {
  json p = c.parameters;
  if (c.declaration == nullptr) return p;
  const json saved = c.declaration->save(c);
  for (auto it = saved.begin(); it != saved.end(); ++it) p[it.key()] = it.value();
  return p;
}

/// The stream writer: fills chunks of kChunkSize bytes and deflates a batch of them in
/// parallel (one per thread), so only a batch is ever held besides the state itself.
class ChunkWriter {
 public:
  using Emit = std::function<void(const char*, std::size_t)>;
  ChunkWriter(Emit emit, int threads)
      : emit_(std::move(emit)), slots_(static_cast<std::size_t>(std::clamp(threads, 1, 64))) {
    raw_.resize(slots_ * std::size_t{kChunkSize});
    out_.resize(slots_);
    zs_.resize(slots_);
    for (std::size_t k = 0; k < slots_; ++k) {
      out_[k].resize(compressBound(kChunkSize));
      // Level 1, raw deflate (the chunk has its own CRC, so no zlib wrapper and Adler-32):
      // the arrays repeat a lot (equal radii, normals, zeros), which level 1 finds at
      // some 200 MB/s; run-length matching alone was three times slower on them.
      if (deflateInit2(&zs_[k], 1, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
        throw std::runtime_error("checkpoint: zlib initialisation failed");
    }
  }
  ~ChunkWriter() {
    for (auto& z : zs_) deflateEnd(&z);
  }
  ChunkWriter(const ChunkWriter&) = delete;
  ChunkWriter& operator=(const ChunkWriter&) = delete;

  void put(const void* data, std::size_t n) {
    const auto* p = static_cast<const char*>(data);
    while (n > 0) {
      const std::size_t take = std::min(n, raw_.size() - fill_);
      std::memcpy(raw_.data() + fill_, p, take);
      fill_ += take;
      p += take;
      n -= take;
      if (fill_ == raw_.size()) flush();
    }
  }
  template <class T>
  void putValue(T v) {
    put(&v, sizeof v);
  }

  /// Flushes the last chunk; the header, which the caller writes at offset 0.
  std::string finish() {
    flush();
    std::string h(CheckpointFile::kHeaderSize, '\0');
    std::memcpy(h.data(), kMagic, sizeof kMagic);
    putLE<std::uint32_t>(h.data() + 8, CheckpointFile::kFormatVersion);
    putLE<std::uint32_t>(h.data() + 12, kernelAbiMajor());
    putLE<std::uint32_t>(h.data() + 16, kernelAbiMinor());
    putLE<std::uint32_t>(h.data() + 20, kChunkSize);
    putLE<std::uint64_t>(h.data() + 24, CheckpointFile::kHeaderSize + emitted_);
    putLE<std::uint64_t>(h.data() + 32, rawSize_);
    putLE<std::uint64_t>(h.data() + 40, chunks_);
    putLE<std::uint32_t>(h.data() + 60, crcOf(0, h.data(), 60));
    return h;
  }
  std::uint64_t fileSize() const { return CheckpointFile::kHeaderSize + emitted_; }

 private:
  void flush() {
    if (fill_ == 0) return;
    const std::size_t n = (fill_ + kChunkSize - 1) / kChunkSize;
    std::vector<std::uint32_t> rawLen(n), packedLen(n);
    std::vector<int> rc(n, Z_OK);
    const auto deflateOne = [&](std::size_t k) {
      rawLen[k] = static_cast<std::uint32_t>(std::min<std::size_t>(kChunkSize, fill_ - k * kChunkSize));
      z_stream& z = zs_[k];
      deflateReset(&z);
      z.next_in = reinterpret_cast<Bytef*>(raw_.data() + k * kChunkSize);
      z.avail_in = rawLen[k];
      z.next_out = reinterpret_cast<Bytef*>(out_[k].data());
      z.avail_out = static_cast<uInt>(out_[k].size());
      rc[k] = deflate(&z, Z_FINISH);
      packedLen[k] = static_cast<std::uint32_t>(out_[k].size() - z.avail_out);
    };
    if (n > 1) {
#pragma omp parallel for schedule(static, 1) num_threads(static_cast <int>(n))
      for (std::size_t k = 0; k < n; ++k) deflateOne(k);
    } else {
      deflateOne(0);
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (rc[k] != Z_STREAM_END) throw std::runtime_error("checkpoint: zlib compression failed");
      const char* data = out_[k].data();
      std::uint32_t len = packedLen[k];
      std::uint32_t tag = len;
      if (len >= rawLen[k]) {  // incompressible: stored as it is
        data = raw_.data() + k * kChunkSize;
        len = rawLen[k];
        tag = len | kStoredFlag;
      }
      char head[kChunkHeader];
      putLE<std::uint32_t>(head, rawLen[k]);
      putLE<std::uint32_t>(head + 4, tag);
      putLE<std::uint32_t>(head + 8, crcOf(crcOf(0, head, 8), data, len));
      emit_(head, kChunkHeader);
      emit_(data, len);
      emitted_ += kChunkHeader + len;
      rawSize_ += rawLen[k];
      ++chunks_;
    }
    fill_ = 0;
  }

  Emit emit_;
  std::size_t slots_;
  std::vector<char> raw_;
  std::size_t fill_ = 0;
  std::vector<std::vector<char>> out_;
  std::vector<z_stream> zs_;
  std::uint64_t emitted_ = 0, rawSize_ = 0, chunks_ = 0;
};

struct Header {
  std::uint32_t chunkSize = 0;
  std::uint64_t fileSize = 0, rawSize = 0, chunks = 0;
};

/// Checks the header against the file's actual size; `have` bytes of it are at `h`.
Header parseHeader(const char* h, std::size_t have, std::uint64_t actualSize, const std::string& file) {
  auto fail = [&](const std::string& why) { throw InputError(file, "", why); };
  if (have < sizeof kMagic || std::memcmp(h, kMagic, sizeof kMagic) != 0)
    fail("not a SudoDEM-NG checkpoint (the file does not start with the .sdck signature)");
  if (have < CheckpointFile::kHeaderSize)
    fail("the checkpoint is truncated (" + std::to_string(actualSize) + " bytes, shorter than its " +
         std::to_string(CheckpointFile::kHeaderSize) + "-byte header)");
  const auto version = getLE<std::uint32_t>(h + 8);
  if (version != CheckpointFile::kFormatVersion) {
    fail("checkpoint format version " + std::to_string(version) + "; this program reads version " +
         std::to_string(CheckpointFile::kFormatVersion) +
         " only (resume it with the SudoDEM-NG that wrote it, or write it again; or the header is damaged)");
  }
  if (crcOf(0, h, 60) != getLE<std::uint32_t>(h + 60)) damaged(file, "its header fails its CRC-32");
  const auto abiMajor = getLE<std::uint32_t>(h + 12), abiMinor = getLE<std::uint32_t>(h + 16);
  const std::string theirs = std::to_string(abiMajor) + "." + std::to_string(abiMinor);
  const std::string ours = std::to_string(kernelAbiMajor()) + "." + std::to_string(kernelAbiMinor());
  if (abiMajor != kernelAbiMajor()) {
    fail("the checkpoint was written by a kernel with plugin ABI " + theirs + "; this kernel has ABI " + ours +
         " (state layouts may differ)");
  }
  // A minor ABI step adds, never changes: a newer kernel reads an older minor's state, an
  // older kernel may not know what a newer one stored.
  if (abiMinor > kernelAbiMinor()) {
    fail("the checkpoint was written by a kernel with plugin ABI " + theirs + ", newer than this kernel's " + ours +
         " (it may hold state this kernel does not know; resume it with a kernel of ABI " + theirs + " or later)");
  }
  Header r;
  r.chunkSize = getLE<std::uint32_t>(h + 20);
  r.fileSize = getLE<std::uint64_t>(h + 24);
  r.rawSize = getLE<std::uint64_t>(h + 32);
  r.chunks = getLE<std::uint64_t>(h + 40);
  if (getLE<std::uint64_t>(h + 48) != 0 || getLE<std::uint32_t>(h + 56) != 0)
    damaged(file, "reserved header bytes are set");
  if (actualSize < r.fileSize) {
    fail("the checkpoint is truncated: " + std::to_string(actualSize) + " of " + std::to_string(r.fileSize) +
         " bytes are present");
  }
  if (actualSize > r.fileSize)
    fail("the checkpoint has " + std::to_string(actualSize - r.fileSize) + " unexpected bytes after its data");
  if (r.chunkSize == 0 || r.chunkSize > kMaxChunkSize)
    damaged(file, "implausible chunk size " + std::to_string(r.chunkSize));
  const std::uint64_t body = r.fileSize - CheckpointFile::kHeaderSize;
  if (r.chunks == 0 || r.chunks > body / kChunkHeader)
    damaged(file, std::to_string(r.chunks) + " chunks cannot be in " + std::to_string(body) + " bytes");
  if (r.rawSize > r.chunks * r.chunkSize || r.rawSize <= (r.chunks - 1) * r.chunkSize)
    damaged(file, "its data size " + std::to_string(r.rawSize) + " disagrees with its " + std::to_string(r.chunks) +
                      " chunks");
  if (r.rawSize / kMaxInflation > body)
    damaged(file, "it claims " + std::to_string(r.rawSize) + " bytes of data, more than " + std::to_string(body) +
                      " compressed bytes can hold");
  return r;
}

/// The stream reader: one chunk at a time, its CRC checked before it is inflated into a
/// buffer of the chunk size the (CRC-checked) header gives.
class ChunkReader {
 public:
  using Source = std::function<void(char*, std::size_t)>;
  ChunkReader(Source src, const Header& h, std::string file) : src_(std::move(src)), h_(h), file_(std::move(file)) {
    packed_.resize(compressBound(h_.chunkSize));
    raw_.resize(h_.chunkSize);
    if (inflateInit2(&z_, -15) != Z_OK) throw std::runtime_error("checkpoint: zlib initialisation failed");
  }
  ~ChunkReader() { inflateEnd(&z_); }
  ChunkReader(const ChunkReader&) = delete;
  ChunkReader& operator=(const ChunkReader&) = delete;

  void get(void* dst, std::size_t n) {
    auto* p = static_cast<char*>(dst);
    while (n > 0) {
      if (at_ == len_) next();
      const std::size_t take = std::min(n, len_ - at_);
      std::memcpy(p, raw_.data() + at_, take);
      at_ += take;
      p += take;
      n -= take;
      consumed_ += take;
    }
  }
  template <class T>
  T value() {
    T v;
    get(&v, sizeof v);
    return v;
  }
  std::uint64_t remaining() const { return h_.rawSize - consumed_; }
  void expectEnd() const {
    if (consumed_ != h_.rawSize || chunk_ != h_.chunks || at_ != len_)
      damaged(file_, "data left after the contact records");
  }

 private:
  void next() {
    if (chunk_ == h_.chunks) damaged(file_, "its data end in the middle of a record");
    char head[kChunkHeader];
    src_(head, kChunkHeader);
    const auto rawLen = getLE<std::uint32_t>(head);
    const auto tag = getLE<std::uint32_t>(head + 4);
    const bool stored = (tag & kStoredFlag) != 0;
    const std::uint32_t len = tag & ~kStoredFlag;
    const std::string which = "chunk " + std::to_string(chunk_ + 1) + " of " + std::to_string(h_.chunks);
    const bool last = chunk_ + 1 == h_.chunks;
    const std::uint64_t expected = last ? h_.rawSize - chunk_ * std::uint64_t{h_.chunkSize} : h_.chunkSize;
    if (rawLen != expected || len > packed_.size() || (stored && len != rawLen))
      damaged(file_, which + " has implausible sizes");
    if (fileAt_ + kChunkHeader + len > h_.fileSize - CheckpointFile::kHeaderSize)
      damaged(file_, which + " runs past the end of the file");
    src_(packed_.data(), len);
    fileAt_ += kChunkHeader + len;
    if (crcOf(crcOf(0, head, 8), packed_.data(), len) != getLE<std::uint32_t>(head + 8))
      damaged(file_, which + " fails its CRC-32");
    if (stored) {
      std::memcpy(raw_.data(), packed_.data(), len);
    } else {
      // Into the chunk-sized buffer: a chunk that would inflate to more is refused.
      inflateReset(&z_);
      z_.next_in = reinterpret_cast<Bytef*>(packed_.data());
      z_.avail_in = len;
      z_.next_out = reinterpret_cast<Bytef*>(raw_.data());
      z_.avail_out = rawLen;
      if (inflate(&z_, Z_FINISH) != Z_STREAM_END || z_.avail_out != 0 || z_.avail_in != 0)
        damaged(file_, which + " does not decompress");
    }
    len_ = rawLen;
    at_ = 0;
    ++chunk_;
  }

  Source src_;
  Header h_;
  std::string file_;
  std::vector<char> packed_, raw_;
  z_stream z_{};
  std::size_t at_ = 0, len_ = 0;
  std::uint64_t consumed_ = 0, chunk_ = 0, fileAt_ = 0;
};

// Contact history (what IGeom/IPhys::saveState write) is mostly objects of numbers and
// number arrays with the same keys for every contact of a type. Such an object is stored
// as a reference to its layout (keys, kinds, lengths; written once, at its first use)
// and 8 bytes per number; any other value as CBOR.
enum ValueKind : std::uint8_t { kFloat = 0, kInt = 1, kUint = 2, kBool = 3, kFloats = 4, kNone = 255 };
constexpr std::uint32_t kBlob = 0xffffffffu;
constexpr std::uint32_t kMaxLayouts = 4096, kMaxArray = 4096;

struct Layout {
  std::vector<std::string> keys;
  std::vector<ValueKind> kinds;
  std::vector<std::uint32_t> lens;
};

ValueKind kindOf(const json& v, std::uint32_t& len) {
  len = 0;
  switch (v.type()) {
    case json::value_t::number_float:
      return kFloat;
    case json::value_t::number_integer:
      return kInt;
    case json::value_t::number_unsigned:
      return kUint;
    case json::value_t::boolean:
      return kBool;
    case json::value_t::array:
      if (v.size() > kMaxArray) return kNone;
      for (const auto& x : v)
        if (!x.is_number_float()) return kNone;
      len = static_cast<std::uint32_t>(v.size());
      return kFloats;
    default:
      return kNone;
  }
}

class StateEncoder {
 public:
  /// Appends the encoding of `state` (of role 0: geometry, 1: physics) to `out`.
  void encode(const json& state, int role, std::string& out) {
    std::size_t& last = last_[role];
    if (state.is_object()) {
      if (last < layouts_.size() && fits(layouts_[last], state)) return values(last, state, out);
      for (std::size_t k = 0; k < layouts_.size(); ++k) {
        if (fits(layouts_[k], state)) {
          last = k;
          return values(k, state, out);
        }
      }
      if (layouts_.size() < kMaxLayouts) {
        Layout l;
        json desc = json::array();
        bool ok = true;
        for (auto it = state.begin(); it != state.end() && ok; ++it) {
          std::uint32_t len = 0;
          const ValueKind k = kindOf(it.value(), len);
          ok = k != kNone;
          l.keys.push_back(it.key());
          l.kinds.push_back(k);
          l.lens.push_back(len);
          desc.push_back({it.key(), static_cast<int>(k), len});
        }
        if (ok) {
          const auto cbor = json::to_cbor(desc);
          appendLE<std::uint32_t>(out, static_cast<std::uint32_t>(layouts_.size()));
          appendLE<std::uint32_t>(out, static_cast<std::uint32_t>(cbor.size()));
          out.append(reinterpret_cast<const char*>(cbor.data()), cbor.size());
          layouts_.push_back(std::move(l));
          last = layouts_.size() - 1;
          return writeValues(layouts_.back(), state, out);
        }
      }
    }
    const auto cbor = json::to_cbor(state);
    appendLE<std::uint32_t>(out, kBlob);
    appendLE<std::uint32_t>(out, static_cast<std::uint32_t>(cbor.size()));
    out.append(reinterpret_cast<const char*>(cbor.data()), cbor.size());
  }

 private:
  static bool fits(const Layout& l, const json& state) {
    if (state.size() != l.keys.size()) return false;
    std::size_t k = 0;
    for (auto it = state.begin(); it != state.end(); ++it, ++k) {
      std::uint32_t len = 0;
      if (it.key() != l.keys[k] || kindOf(it.value(), len) != l.kinds[k] || len != l.lens[k]) return false;
    }
    return true;
  }
  void values(std::size_t k, const json& state, std::string& out) {
    appendLE<std::uint32_t>(out, static_cast<std::uint32_t>(k));
    writeValues(layouts_[k], state, out);
  }
  static void writeValues(const Layout& l, const json& state, std::string& out) {
    std::size_t k = 0;
    for (auto it = state.begin(); it != state.end(); ++it, ++k) {
      const json& v = it.value();
      switch (l.kinds[k]) {
        case kFloat:
          appendLE<double>(out, v.get<double>());
          break;
        case kInt:
          appendLE<std::int64_t>(out, v.get<std::int64_t>());
          break;
        case kUint:
          appendLE<std::uint64_t>(out, v.get<std::uint64_t>());
          break;
        case kBool:
          appendLE<std::uint64_t>(out, v.get<bool>() ? 1 : 0);
          break;
        case kFloats:
          for (const auto& x : v) appendLE<double>(out, x.get<double>());
          break;
        default:
          break;
      }
    }
  }

  std::vector<Layout> layouts_;
  std::size_t last_[2] = {0, 0};
};

/// Reads the contact records: bounds-checked, every failure a std::runtime_error.
class RecordCursor {
 public:
  RecordCursor(const std::uint8_t* p, std::size_t n) : p_(p), left_(n) {}
  const std::uint8_t* take(std::size_t n) {
    if (n > left_) throw std::runtime_error("the contact records end early");
    const auto* at = p_;
    p_ += n;
    left_ -= n;
    return at;
  }
  template <class T>
  T value() {
    return getLE<T>(take(sizeof(T)));
  }
  std::size_t left() const { return left_; }

 private:
  const std::uint8_t* p_;
  std::size_t left_;
};

class StateDecoder {
 public:
  json decode(RecordCursor& c) {
    const auto ref = c.value<std::uint32_t>();
    if (ref == kBlob) {
      const auto n = c.value<std::uint32_t>();
      const auto* p = c.take(n);
      return JsonReader::fromCbor(p, n);
    }
    if (ref == layouts_.size() && ref < kMaxLayouts) {
      const auto n = c.value<std::uint32_t>();
      const auto* p = c.take(n);
      const json desc = JsonReader::fromCbor(p, n);
      Layout l;
      if (!desc.is_array()) throw std::runtime_error("a state layout is not an array");
      for (const auto& e : desc) {
        if (!e.is_array() || e.size() != 3 || !e[0].is_string() || !e[1].is_number_unsigned() ||
            !e[2].is_number_unsigned())
          throw std::runtime_error("a state layout entry is not [key, kind, length]");
        const auto kind = e[1].get<unsigned>();
        const auto len = e[2].get<std::uint64_t>();
        if (kind > kFloats || len > kMaxArray || (kind != kFloats && len != 0))
          throw std::runtime_error("a state layout entry has an unknown kind or length");
        l.keys.push_back(e[0].get<std::string>());
        l.kinds.push_back(static_cast<ValueKind>(kind));
        l.lens.push_back(static_cast<std::uint32_t>(len));
      }
      layouts_.push_back(std::move(l));
    } else if (ref >= layouts_.size()) {
      throw std::runtime_error("a state refers to layout " + std::to_string(ref) + " of " +
                               std::to_string(layouts_.size()));
    }
    const Layout& l = layouts_[ref];
    json out = json::object();
    for (std::size_t k = 0; k < l.keys.size(); ++k) {
      json& v = out[l.keys[k]];
      switch (l.kinds[k]) {
        case kFloat:
          v = c.value<double>();
          break;
        case kInt:
          v = c.value<std::int64_t>();
          break;
        case kUint:
          v = c.value<std::uint64_t>();
          break;
        case kBool:
          v = c.value<std::uint64_t>() != 0;
          break;
        case kFloats: {
          v = json::array();
          auto& a = v.get_ref<json::array_t&>();
          a.reserve(l.lens[k]);
          for (std::uint32_t i = 0; i < l.lens[k]; ++i) a.emplace_back(c.value<double>());
          break;
        }
        default:
          break;
      }
    }
    return out;
  }

 private:
  std::vector<Layout> layouts_;
};

json metadata(const Simulation& sim, json& shapesOut, std::vector<std::int32_t>& shapeIndex) {
  const Scene& s = sim.scene;
  json j;
  j["info"] = sim.checkpointInfo;
  j["scene"] = sim.resolved;
  j["sceneFile"] = s.sceneFile.string();
  j["outputDir"] = s.outputDir.string();
  j["header"] = {{"dt", s.dt},
                 {"time", s.time},
                 {"iter", s.iter},
                 {"seed", s.seed},
                 {"dimension", s.dimension},
                 {"events", s.events},
                 {"bodiesVersion", s.bodiesVersion}};
  j["progress"] = {{"stage", sim.position.stage},
                   {"stageStarted", sim.position.stageStarted},
                   {"actionsDone", sim.position.actionsDone},
                   {"stageSteps", sim.position.stageSteps},
                   {"runSteps", sim.position.runSteps}};
  json mats = json::array();
  for (const auto& m : s.materials) mats.push_back(m ? currentParameters(*m) : json());
  j["materials"] = mats;

  // Shapes: one entry per distinct parameter set (a packing of equal spheres stores one).
  const auto& b = s.bodies;
  shapesOut = json::array();
  std::map<std::string, std::int32_t> seen;
  std::unordered_map<const Shape*, std::int32_t> byObject;
  shapeIndex.resize(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Shape* sh = b.shape[i].get();
    auto known = byObject.find(sh);
    if (known == byObject.end()) {
      const json& p = sh->parameters;
      auto [it, added] = seen.try_emplace(p.dump(), static_cast<std::int32_t>(shapesOut.size()));
      if (added) shapesOut.push_back(p);
      known = byObject.emplace(sh, it->second).first;
    }
    shapeIndex[i] = known->second;
  }
  j["bodies"] = {{"count", b.size()}, {"shapes", shapesOut}};

  json engines = json::array();
  for (const auto& e : s.engines) {
    json st = json::object();
    e->saveState(st);
    engines.push_back({{"parameters", currentParameters(*e)}, {"dead", e->dead}, {"state", st}});
  }
  j["engines"] = engines;
  j["contacts"] = {{"count", s.contacts.size()}};
  return j;
}

/// The whole state through `w`: metadata, body arrays, contact records.
void encodeState(const Simulation& sim, ChunkWriter& w) {
  const Scene& s = sim.scene;
  const auto& b = s.bodies;
  using clock = std::chrono::steady_clock;
  auto t = clock::now();
  std::string phases;
  auto phase = [&](const char* what) {
    const auto now = clock::now();
    char buf[64];
    std::snprintf(buf, sizeof buf, " %s %.0f ms", what, 1e3 * std::chrono::duration<double>(now - t).count());
    phases += buf;
    t = now;
  };
  json shapes;
  std::vector<std::int32_t> shapeIndex;
  const std::vector<std::uint8_t> meta = json::to_cbor(metadata(sim, shapes, shapeIndex));
  phase("metadata");
  w.putValue<std::uint64_t>(meta.size());
  w.put(meta.data(), meta.size());
  const std::size_t n = b.size();
  auto arr = [&](const auto& v, std::size_t elem) {
    if (v.size() != n) throw std::logic_error("checkpoint: body arrays of different lengths");
    w.put(v.data(), n * elem);
  };
  arr(shapeIndex, 4);
  arr(b.material, 4);
  arr(b.pos, 24);
  arr(b.vel, 24);
  arr(b.angVel, 24);
  arr(b.angMom, 24);
  arr(b.force, 24);
  arr(b.torque, 24);
  arr(b.inertia, 24);
  arr(b.ori, 32);
  arr(b.mass, 8);
  arr(b.aabbMin, 24);
  arr(b.aabbMax, 24);
  arr(b.color, 24);
  arr(b.blockedDOFs, 1);
  std::vector<std::uint32_t> labelLength(n);
  for (std::size_t i = 0; i < n; ++i) labelLength[i] = static_cast<std::uint32_t>(b.label[i].size());
  arr(labelLength, 4);
  for (const auto& l : b.label) w.put(l.data(), l.size());
  phase("bodies");

  // Contacts in container order: the force gather sums in this order.
  StateEncoder enc;
  std::string rec;
  json state;
  for (const Contact& c : s.contacts) {
    rec.clear();
    appendLE<std::int32_t>(rec, c.id1);
    appendLE<std::int32_t>(rec, c.id2);
    appendLE<std::int64_t>(rec, c.iterMadeReal);
    // The geometry functor's scratch decides whether it searches next step, so it is state.
    for (int k = 0; k < 3; ++k) appendLE<std::int16_t>(rec, c.narrowPhaseHint[k]);
    const std::uint8_t flags = (c.ig2 != nullptr ? kResolved : 0) | (c.geom ? kHasGeom : 0) | (c.phys ? kHasPhys : 0);
    rec.push_back(static_cast<char>(flags));
    if (c.geom) {
      state = json::object();
      c.geom->saveState(state);
      enc.encode(state, 0, rec);
    }
    if (c.phys) {
      state = json::object();
      c.phys->saveState(state);
      enc.encode(state, 1, rec);
    }
    w.put(rec.data(), rec.size());
  }
  phase("contacts");
  log::debug("checkpoint phases:" + phases + " (deflate included)");
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string vec3(const double* v, int n) {
  std::string s = "(";
  for (int k = 0; k < n; ++k) s += (k ? ", " : "") + number(v[k]);
  return s + ")";
}

/// What a resumed run would trust without looking: a time step, counters, every body's
/// state. Refused with the body and the field named.
void validate(const json& ck, const std::string& file) {
  auto fail = [&](const std::string& why) { throw InputError(file, "", why); };
  try {
    const json& h = ck.at("header");
    const json& dtj = h.at("dt");
    if (!dtj.is_number()) damaged(file, "its time step is not a number");
    const double dt = dtj.get<double>();
    if (!std::isfinite(dt) || dt <= 0)
      fail("the checkpoint's time step dt = " + number(dt) + " is not a positive finite number");
    const json& tj = h.at("time");
    if (!tj.is_number() || !std::isfinite(tj.get<double>()))
      fail("the checkpoint's time " + (tj.is_number() ? number(tj.get<double>()) : tj.dump()) + " is not finite");
    for (const char* k : {"iter", "bodiesVersion", "seed"}) {
      const json& v = h.at(k);
      if (!v.is_number_integer() || (!v.is_number_unsigned() && v.get<long long>() < 0))
        fail(std::string("the checkpoint's '") + k + "' = " + v.dump() + " is not a non-negative integer");
    }
    const int d = h.at("dimension").get<int>();
    if (d != 2 && d != 3) fail("the checkpoint's dimension " + std::to_string(d) + " is neither 2 nor 3");
    const json& pr = ck.at("progress");
    for (const char* k : {"stage", "actionsDone", "stageSteps", "runSteps"}) {
      const json& v = pr.at(k);
      if (!v.is_number_integer() || (!v.is_number_unsigned() && v.get<long long>() < 0))
        fail(std::string("the checkpoint's run position '") + k + "' = " + v.dump() + " is not a non-negative integer");
    }
    if (!pr.at("stageStarted").is_boolean()) fail("the checkpoint's run position 'stageStarted' is not true or false");
    if (!ck.at("materials").is_array() || !ck.at("engines").is_array() || !ck.at("scene").is_object())
      fail("the checkpoint is damaged (its materials, engines or scene have the wrong type)");
    const json& bj = ck.at("bodies");
    const auto n = bj.at("count").get<std::size_t>();
    const auto nShapes = bj.at("shapes").size();
    auto bytes = [&](const char* key) { return bj.at(key).get_binary().data(); };
    const auto* shape = bytes("shape");
    const auto* mat = bytes("material");
    for (std::size_t i = 0; i < n; ++i) {
      const auto si = getLE<std::int32_t>(shape + 4 * i);
      if (si < 0 || static_cast<std::size_t>(si) >= nShapes)
        fail("body " + std::to_string(i) + ": shape index " + std::to_string(si) + " is not one of the " +
             std::to_string(nShapes) + " shapes");
      const auto mi = getLE<std::int32_t>(mat + 4 * i);
      if (mi < 0) fail("body " + std::to_string(i) + ": material index " + std::to_string(mi) + " is negative");
    }
    // The bounds are left out: a wall's is infinite.
    struct Field {
      const char* key;
      int n;
      bool nonNegative;
    };
    for (const Field f :
         {Field{"pos", 3, false}, Field{"vel", 3, false}, Field{"angVel", 3, false}, Field{"angMom", 3, false},
          Field{"force", 3, false}, Field{"torque", 3, false}, Field{"inertia", 3, true}, Field{"ori", 4, false},
          Field{"mass", 1, true}, Field{"color", 3, false}}) {
      const auto* p = bytes(f.key);
      for (std::size_t i = 0; i < n; ++i) {
        double v[4];
        std::memcpy(v, p + 8 * static_cast<std::size_t>(f.n) * i, 8 * static_cast<std::size_t>(f.n));
        for (int k = 0; k < f.n; ++k) {
          if (!std::isfinite(v[k]))
            fail("body " + std::to_string(i) + ": its " + f.key + " " + vec3(v, f.n) + " is not finite");
          if (f.nonNegative && v[k] < 0)
            fail("body " + std::to_string(i) + ": its " + f.key + " " + vec3(v, f.n) + " is negative");
        }
      }
    }
  } catch (const json::exception& e) {
    damaged(file, e.what());
  }
}

/// Reads the stream after the header into the checkpoint document.
json decodeStream(ChunkReader& r, const std::string& file) {
  const auto metaLen = r.value<std::uint64_t>();
  if (metaLen > r.remaining())
    damaged(file, "its metadata claims " + std::to_string(metaLen) + " bytes, more than the data hold");
  json meta;
  {
    std::vector<std::uint8_t> cbor(metaLen);
    r.get(cbor.data(), cbor.size());
    try {
      meta = JsonReader::fromCbor(cbor.data(), cbor.size());
    } catch (const std::exception& e) {
      damaged(file, std::string("its metadata do not decode: ") + e.what());
    }
  }
  try {
    if (!meta.is_object() || !meta.contains("scene") || !meta.contains("header") || !meta.contains("bodies") ||
        !meta.contains("contacts"))
      damaged(file, "no scene, header, bodies or contacts");
    json& bj = meta["bodies"];
    const auto n = bj.at("count").get<std::uint64_t>();
    if (!bj.at("shapes").is_array()) damaged(file, "its shapes are not a list");
    if (n > r.remaining() / bytesPerBody())
      damaged(file, std::to_string(n) + " bodies cannot be in " + std::to_string(r.remaining()) + " bytes of data");
    for (const auto& a : kBodyArrays) {
      std::vector<std::uint8_t> v(n * a.elem);
      r.get(v.data(), v.size());
      bj[a.name] = json::binary(std::move(v));
    }
    std::uint64_t labelBytes = 0;
    const auto* lens = bj["labelLength"].get_binary().data();
    for (std::size_t i = 0; i < n; ++i) labelBytes += getLE<std::uint32_t>(lens + 4 * i);
    if (labelBytes > r.remaining())
      damaged(file, "labels of " + std::to_string(labelBytes) + " bytes cannot be in the data left");
    std::vector<std::uint8_t> labels(labelBytes);
    r.get(labels.data(), labels.size());
    bj["labels"] = json::binary(std::move(labels));

    json& cj = meta["contacts"];
    const auto m = cj.at("count").get<std::uint64_t>();
    if (m > r.remaining() / kContactFixed)
      damaged(file, std::to_string(m) + " contacts cannot be in " + std::to_string(r.remaining()) + " bytes of data");
    std::vector<std::uint8_t> records(r.remaining());
    r.get(records.data(), records.size());
    cj["records"] = json::binary(std::move(records));
  } catch (const json::exception& e) {
    damaged(file, e.what());
  }
  r.expectEnd();
  validate(meta, file);
  return meta;
}

std::string fileError(int err) { return std::strerror(err); }

}  // namespace

std::string CheckpointFile::encode(const Simulation& sim) {
  std::string out(kHeaderSize, '\0');
  ChunkWriter w([&](const char* p, std::size_t n) { out.append(p, n); }, sim.scene.threads);
  encodeState(sim, w);
  const std::string h = w.finish();
  out.replace(0, kHeaderSize, h);
  return out;
}

json CheckpointFile::decode(std::string_view b, const std::string& file) {
  const Header h = parseHeader(b.data(), b.size(), b.size(), file);
  std::size_t at = kHeaderSize;
  ChunkReader r(
      [&](char* dst, std::size_t n) {
        if (n > b.size() - at) throw InputError(file, "", "the checkpoint is truncated");
        std::memcpy(dst, b.data() + at, n);
        at += n;
      },
      h, file);
  return decodeStream(r, file);
}

void CheckpointFile::write(const fs::path& file, const Simulation& sim) {
  if (file.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
  }
  const auto t0 = std::chrono::steady_clock::now();
  AtomicFile out(file);
  const std::string placeholder(kHeaderSize, '\0');
  out.write(placeholder.data(), placeholder.size());
  ChunkWriter w([&](const char* p, std::size_t n) { out.write(p, n); }, sim.scene.threads);
  encodeState(sim, w);
  const std::string h = w.finish();
  out.writeAt(h.data(), h.size(), 0);
  out.commit();
  const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f", ms);
  log::info("checkpoint " + file.string() + ": " + std::to_string(w.fileSize()) + " bytes in " + buf + " ms (step " +
            std::to_string(sim.scene.iter) + ")");
}

json CheckpointFile::read(const fs::path& path) {
  const std::string file = path.string();
  // Non-blocking: opening a FIFO must not wait for a writer; it is refused below.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) {
    const int err = errno;
    if (err == ENOENT) throw InputError(file, "", "no such checkpoint file");
    throw InputError(file, "", "cannot read the checkpoint file: " + fileError(err));
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw InputError(file, "", "cannot read the checkpoint file: " + fileError(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(file, "", "is a directory, not a checkpoint file");
  if (!S_ISREG(st.st_mode))
    throw InputError(file, "", "is not a regular file (a device, FIFO or socket), so it cannot be a checkpoint");
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size > kMaxFileSize)
    throw InputError(file, "",
                     "the file has " + std::to_string(size) + " bytes, more than the " +
                         std::to_string(kMaxFileSize >> 30) + " GiB a checkpoint may have");
  auto readExact = [&](char* dst, std::size_t n) {
    while (n > 0) {
      const ssize_t got = ::read(fd, dst, n);
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) throw InputError(file, "", "cannot read the checkpoint file: " + fileError(errno));
      if (got == 0) throw InputError(file, "", "the checkpoint is truncated (it ended while being read)");
      dst += got;
      n -= static_cast<std::size_t>(got);
    }
  };
  char head[kHeaderSize];
  const std::size_t have = static_cast<std::size_t>(std::min<std::uint64_t>(size, kHeaderSize));
  readExact(head, have);
  const Header h = parseHeader(head, have, size, file);
  const auto t0 = std::chrono::steady_clock::now();
  ChunkReader r(readExact, h, file);
  json ck = decodeStream(r, file);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f",
                1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  log::info("checkpoint " + file + ": " + std::to_string(size) + " bytes read in " + buf + " ms");
  return ck;
}

void CheckpointFile::restoreBodies(const json& ckpt, Scene& scene, ComponentFactory& factory,
                                   const std::string& pointer) {
  auto& diag = factory.diagnostics();
  const std::size_t first = scene.bodies.size();
  try {
    const json& bj = ckpt.at("bodies");
    const auto n = bj.at("count").get<std::size_t>();
    const json& shapes = bj.at("shapes");
    std::vector<std::shared_ptr<Shape>> built;
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      auto sh = std::dynamic_pointer_cast<Shape>(factory.build(Kind::Shape, shapes[k], pointer));
      if (!sh) return;  // reported (a plugin missing, say)
      built.push_back(sh);
    }
    auto array = [&](const char* key, std::size_t elem) {
      const auto& v = bj.at(key).get_binary();
      if (v.size() != n * elem) throw std::runtime_error(std::string("body array '") + key + "' has the wrong length");
      return v.data();
    };
    const auto* shapeIdx = array("shape", 4);
    const auto* mats = array("material", 4);
    const auto* pos = array("pos", 24);
    const auto* lens = array("labelLength", 4);
    const auto& labels = bj.at("labels").get_binary();
    auto& b = scene.bodies;
    const std::size_t total = first + n;
    b.pos.reserve(total), b.vel.reserve(total), b.angVel.reserve(total), b.angMom.reserve(total);
    b.force.reserve(total), b.torque.reserve(total), b.inertia.reserve(total), b.ori.reserve(total);
    b.mass.reserve(total), b.radius.reserve(total), b.blockedDOFs.reserve(total), b.aspherical.reserve(total);
    b.shape.reserve(total);
    b.shapeType.reserve(total), b.material.reserve(total), b.aabbMin.reserve(total), b.aabbMax.reserve(total);
    b.label.reserve(total), b.color.reserve(total);
    std::size_t labelAt = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto si = getLE<std::int32_t>(shapeIdx + 4 * i);
      const auto mi = getLE<std::int32_t>(mats + 4 * i);
      if (si < 0 || static_cast<std::size_t>(si) >= built.size()) throw std::runtime_error("shape index out of range");
      if (mi < 0 || static_cast<std::size_t>(mi) >= scene.materials.size())
        throw std::runtime_error("body " + std::to_string(i) + ": material index " + std::to_string(mi) +
                                 " out of range");
      // Bodies with the same shape parameters share one shape object (shapes are immutable).
      const auto id =
          static_cast<std::size_t>(b.add(built[static_cast<std::size_t>(si)], mi, getLE<Vector3r>(pos + 24 * i)));
      (void)id;
      const auto len = getLE<std::uint32_t>(lens + 4 * i);
      if (len > labels.size() - labelAt) throw std::runtime_error("labels run past their bytes");
      b.label.back().assign(reinterpret_cast<const char*>(labels.data()) + labelAt, len);
      labelAt += len;
    }
    if (labelAt != labels.size()) throw std::runtime_error("label bytes left over");
    auto copy = [&](auto& dst, const char* key) {
      using T = typename std::decay_t<decltype(dst)>::value_type;
      const auto* src = array(key, sizeof(T));
      if (n > 0) std::memcpy(static_cast<void*>(dst.data() + first), src, n * sizeof(T));
    };
    copy(b.vel, "vel");
    copy(b.angVel, "angVel");
    copy(b.angMom, "angMom");
    copy(b.force, "force");
    copy(b.torque, "torque");
    copy(b.inertia, "inertia");
    copy(b.ori, "ori");
    copy(b.mass, "mass");
    copy(b.aabbMin, "aabbMin");
    copy(b.aabbMax, "aabbMax");
    copy(b.color, "color");
    copy(b.blockedDOFs, "blockedDOFs");
  } catch (const std::exception& e) {
    // No half-restored body list: drop what this call added.
    std::vector<std::uint8_t> added(scene.bodies.size(), 0);
    for (std::size_t i = first; i < added.size(); ++i) added[i] = 1;
    scene.bodies.removeIf(added);
    diag.error(pointer, std::string("the checkpoint's bodies cannot be read: ") + e.what());
  }
}

void CheckpointFile::restoreContacts(const json& ckpt, Simulation& sim, Diagnostics& diag, const std::string& pointer) {
  Scene& scene = sim.scene;
  const auto n = static_cast<BodyId>(scene.bodies.size());
  try {
    const json& cj = ckpt.at("contacts");
    const auto m = cj.at("count").get<std::size_t>();
    const auto& bytes = cj.at("records").get_binary();
    RecordCursor cur(bytes.data(), bytes.size());
    StateDecoder dec;
    for (std::size_t k = 0; k < m; ++k) {
      const auto id1 = cur.value<std::int32_t>(), id2 = cur.value<std::int32_t>();
      const auto iterMadeReal = cur.value<std::int64_t>();
      std::int16_t hint[3];
      for (auto& h : hint) h = cur.value<std::int16_t>();
      const auto flags = cur.value<std::uint8_t>();
      const std::string which =
          "contact " + std::to_string(k) + " (" + std::to_string(id1) + ", " + std::to_string(id2) + ")";
      if (id1 < 0 || id2 < 0 || id1 >= n || id2 >= n || id1 == id2)
        throw std::runtime_error(which + " names a body that does not exist");
      if ((flags & ~(kResolved | kHasGeom | kHasPhys)) != 0) throw std::runtime_error(which + " has unknown flags");
      json geom, phys;
      try {
        if ((flags & kHasGeom) != 0) geom = dec.decode(cur);
        if ((flags & kHasPhys) != 0) phys = dec.decode(cur);
      } catch (const std::exception& e) {
        throw std::runtime_error(which + ": its history does not decode (" + e.what() + ")");
      }
      if (!scene.contacts.insert(id1, id2)) throw std::runtime_error(which + " is listed twice");
      // insert() appends: the new contact is the last one.
      Contact& c = scene.contacts[scene.contacts.size() - 1];
      c.id1 = id1;
      c.id2 = id2;
      c.iterMadeReal = iterMadeReal;
      for (std::size_t k3 = 0; k3 < 3; ++k3) c.narrowPhaseHint[k3] = hint[k3];
      if ((flags & kResolved) == 0) continue;
      if (!sim.dispatcher.resolve(scene, c) || c.id1 != id1) {
        throw std::runtime_error(
            which + ": the dispatch tables of this scene have no functors for the pair in its saved order");
      }
      if (!geom.is_null()) {
        c.geom = c.ig2->newGeom();
        if (!c.geom)
          throw std::runtime_error(which + ": the geometry functor " + c.ig2->typeName +
                                   " cannot restore contacts (it has no newGeom())");
        c.geom->loadState(geom);
      }
      if (!phys.is_null()) {
        c.phys = c.ip2->newPhys();
        if (!c.phys)
          throw std::runtime_error(which + ": the physics functor " + c.ip2->typeName +
                                   " cannot restore contacts (it has no newPhys())");
        c.phys->loadState(phys);
      }
    }
    if (cur.left() != 0) throw std::runtime_error(std::to_string(cur.left()) + " bytes after the last contact");
  } catch (const std::exception& e) {
    scene.contacts.clear();
    diag.error(pointer, std::string("the checkpoint's contacts cannot be restored: ") + e.what());
  }
}

}  // namespace sudodem

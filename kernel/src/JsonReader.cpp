// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/JsonReader.hpp"

#include <cstdio>
#include <fstream>
#include <vector>

#include "sudodem/kernel/Diagnostics.hpp"

namespace sudodem {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

/// Builds the document from SAX events and refuses it as soon as it nests too deep: the
/// parser's own stack and the document's recursive copies stay shallow.
class BoundedDomBuilder {
 public:
  explicit BoundedDomBuilder(std::size_t maxDepth) : maxDepth_(maxDepth) {}

  bool null() { return add(json(nullptr)); }
  bool boolean(bool v) { return add(json(v)); }
  bool number_integer(json::number_integer_t v) { return add(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return add(json(v)); }
  bool number_float(json::number_float_t v, const json::string_t&) { return add(json(v)); }
  bool string(json::string_t& v) { return add(json(std::move(v))); }
  bool binary(json::binary_t& v) { return add(json(json::binary_t(std::move(v)))); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool key(json::string_t& k) {
    levels_.back().key = k;
    return true;
  }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& e) {
    errorPosition_ = position;
    errorToken_ = token;
    errorId_ = e.id;
    errorWhat_ = e.what();
    return false;
  }

  json& document() { return root_; }
  bool tooDeep() const { return tooDeep_; }
  /// The pointer of the container that holds the first too-deep value, shortened.
  const std::string& deepPointer() const { return deepPointer_; }
  int errorId() const { return errorId_; }
  std::size_t errorPosition() const { return errorPosition_; }
  const std::string& errorToken() const { return errorToken_; }
  const std::string& errorWhat() const { return errorWhat_; }

 private:
  struct Level {
    json* value;
    std::string key;  ///< of the next member (objects)
  };

  /// Places `v` in the container being built (or as the root); returns where it went.
  json* place(json&& v) {
    if (levels_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    json& c = *levels_.back().value;
    if (c.is_array()) {
      c.push_back(std::move(v));
      return &c.back();
    }
    json& slot = c[levels_.back().key];
    slot = std::move(v);
    return &slot;
  }
  bool add(json&& v) {
    place(std::move(v));
    return true;
  }
  bool open(json&& container) {
    if (levels_.size() >= maxDepth_) {
      tooDeep_ = true;
      deepPointer_ = pointerHere();
      return false;
    }
    json* where = place(std::move(container));
    levels_.push_back({where, {}});
    return true;
  }
  bool close() {
    levels_.pop_back();
    return true;
  }
  std::string pointerHere() const {
    constexpr std::size_t kShown = 6;
    std::string p;
    for (std::size_t i = 0; i < levels_.size() && i < kShown; ++i) {
      const json& c = *levels_[i].value;
      p += "/" + (c.is_array() ? std::to_string(c.empty() ? 0 : c.size() - 1) : pointerEscape(levels_[i].key));
    }
    if (levels_.size() > kShown) p += "/...";
    return p;
  }

  std::size_t maxDepth_;
  json root_;
  std::vector<Level> levels_;
  bool tooDeep_ = false;
  std::string deepPointer_;
  int errorId_ = 0;
  std::size_t errorPosition_ = 0;
  std::string errorToken_, errorWhat_;
};

/// The byte offset of the first opening bracket nested `depth` deep (outside strings).
std::size_t offsetOfDepth(const std::string& text, std::size_t depth) {
  std::size_t d = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        inString = false;
      }
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++d == depth) return i;
    } else if ((c == ']' || c == '}') && d > 0) {
      --d;
    }
  }
  return text.size();
}

std::string where(const std::string& fileName, std::size_t line, std::size_t col) {
  return fileName + ":" + std::to_string(line) + ":" + std::to_string(col);
}

}  // namespace

std::string JsonReader::position(const std::string& text, std::size_t offset, std::size_t* line, std::size_t* column) {
  std::size_t l = 1, c = 1;
  const std::size_t upto = std::min(offset, text.size());
  for (std::size_t i = 0; i < upto; ++i) {
    if (text[i] == '\n') {
      ++l;
      c = 1;
    } else {
      ++c;
    }
  }
  if (line != nullptr) *line = l;
  if (column != nullptr) *column = c;
  return "line " + std::to_string(l) + ", column " + std::to_string(c);
}

json JsonReader::fromCbor(const std::uint8_t* data, std::size_t size, std::size_t maxDepth) {
  BoundedDomBuilder builder(maxDepth);
  if (json::sax_parse(data, data + size, &builder, json::input_format_t::cbor)) return std::move(builder.document());
  if (builder.tooDeep()) {
    throw std::runtime_error("CBOR nested deeper than " + std::to_string(maxDepth) + " levels (in " +
                             builder.deepPointer() + ")");
  }
  throw std::runtime_error(builder.errorWhat());
}

json JsonReader::parse(const std::string& text, const std::string& fileName, std::size_t maxDepth) {
  return parseOrThrow(text, fileName, maxDepth, true);
}

std::optional<json> JsonReader::parseIfJson(const std::string& text, const std::string& name, std::size_t maxDepth) {
  try {
    return parseOrThrow(text, name, maxDepth, false);
  } catch (const SyntaxError&) {
    return std::nullopt;
  }
}

json JsonReader::parseOrThrow(const std::string& text, const std::string& fileName, std::size_t maxDepth,
                              bool describeSyntax) {
  BoundedDomBuilder builder(maxDepth);
  if (json::sax_parse(text, &builder)) return std::move(builder.document());
  std::size_t line = 0, col = 0;
  if (builder.tooDeep()) {
    const std::string at = position(text, offsetOfDepth(text, maxDepth + 1), &line, &col);
    throw InputError(where(fileName, line, col), "",
                     "JSON nested deeper than " + std::to_string(maxDepth) + " levels at " + at + " (in " +
                         builder.deepPointer() + "): arrays and objects inside each other that deep are refused");
  }
  const std::string& token = builder.errorToken();
  if (builder.errorId() == 406) {
    // The position is just past the number; its first digit is what an editor should show.
    std::size_t start = builder.errorPosition() >= token.size() ? builder.errorPosition() - token.size() : 0;
    while (start > 0 && text.compare(start, token.size(), token) != 0) --start;
    const std::string at = position(text, start, &line, &col);
    std::string shown = token.size() > 40 ? token.substr(0, 37) + "..." : token;
    throw InputError(
        where(fileName, line, col), "",
        "number out of range at " + at + ": " + shown + " is beyond the largest number a double holds (about 1.8e308)");
  }
  if (!describeSyntax) throw SyntaxError{};
  // A syntax error: the position is that of the character that did not fit.
  const std::size_t p = builder.errorPosition();
  const std::string at = position(text, p == 0 ? 0 : p - 1, &line, &col);
  const std::string& what = builder.errorWhat();
  // nlohmann's message: "[json.exception.parse_error.101] parse error at line 3, column 1: syntax error ..."
  const auto colon = what.find(": ", what.find("parse error"));
  const std::string detail = colon == std::string::npos ? what : what.substr(colon + 2);
  throw InputError(where(fileName, line, col), "", "invalid JSON at " + at + ": " + detail);
}

std::string JsonReader::readAtMost(std::istream& in, std::uintmax_t maxBytes) {
  std::string text;
  std::vector<char> buf(1 << 16);
  while (in.read(buf.data(), static_cast<std::streamsize>(buf.size())) || in.gcount() > 0) {
    text.append(buf.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > maxBytes) break;
  }
  return text;
}

json JsonReader::readFile(const fs::path& file, std::uintmax_t maxBytes, std::size_t maxDepth) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec || !fs::exists(st)) {
    if (ec && ec != std::errc::no_such_file_or_directory)
      throw InputError(file.string(), "", "cannot read the scene file: " + ec.message());
    throw InputError(file.string(), "", "no such scene file");
  }
  if (fs::is_directory(st)) throw InputError(file.string(), "", "is a directory, not a scene file");
  if (!fs::is_regular_file(st)) {
    const char* kind = fs::is_fifo(st)             ? "a FIFO (named pipe)"
                       : fs::is_character_file(st) ? "a character device"
                       : fs::is_block_file(st)     ? "a block device"
                       : fs::is_socket(st)         ? "a socket"
                                                   : "not a regular file";
    throw InputError(file.string(), "",
                     std::string("is ") + kind + ", not a regular file: a scene must be a regular JSON file");
  }
  const std::uintmax_t size = fs::file_size(file, ec);
  auto tooLarge = [&](std::uintmax_t bytes) {
    return InputError(file.string(), "",
                      "the scene file has " + std::to_string(bytes) + " bytes, more than the limit of " +
                          std::to_string(maxBytes) + " (" + std::to_string(maxBytes >> 20) +
                          " MiB); make many bodies with a generator instead of listing them");
  };
  if (!ec && size > maxBytes) throw tooLarge(size);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "", "cannot read the scene file (permission denied?)");
  const std::string text = readAtMost(in, maxBytes);
  if (text.size() > maxBytes) throw tooLarge(text.size());
  if (in.bad()) throw InputError(file.string(), "", "cannot read the scene file (read error)");
  return parse(text, file.string(), maxDepth);
}

}  // namespace sudodem

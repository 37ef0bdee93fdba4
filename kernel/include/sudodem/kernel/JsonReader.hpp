// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <istream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace sudodem {

/// Reads JSON that comes from users (scene files, --set values) within limits that keep a
/// hostile document from crashing the program: nesting depth is checked while the text is
/// parsed (a SAX handler builds the document, so neither the parser nor any later copy or
/// dump, which recurse, ever sees a deeper one), numbers must be finite doubles, and files
/// must be regular files of bounded size. Every refusal is an InputError naming the file
/// and the position (line:column).
class JsonReader {
 public:
  /// Deepest nesting of arrays and objects accepted; scenes need about 6.
  static constexpr std::size_t kMaxDepth = 200;
  /// Largest scene file read (64 MiB): a million explicit bodies take about 150 MB of JSON,
  /// use a generator for more.
  static constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{64} << 20;

  /// Parses `text`; `fileName` names it in messages.
  static nlohmann::json parse(const std::string& text, const std::string& fileName, std::size_t maxDepth = kMaxDepth);
  /// Like parse(), but nullopt when `text` is no JSON at all (a syntax error), for values
  /// that may also be plain strings (--set); JSON beyond the limits still throws.
  static std::optional<nlohmann::json> parseIfJson(const std::string& text, const std::string& name,
                                                   std::size_t maxDepth = kMaxDepth);
  /// Reads and parses a regular file of at most `maxBytes`.
  static nlohmann::json readFile(const std::filesystem::path& file, std::uintmax_t maxBytes = kMaxFileBytes,
                                 std::size_t maxDepth = kMaxDepth);
  /// Decodes CBOR (checkpoint metadata and states) with the same depth limit; a document
  /// that does not decode or nests too deep throws std::runtime_error saying which.
  static nlohmann::json fromCbor(const std::uint8_t* data, std::size_t size, std::size_t maxDepth = kMaxDepth);
  /// Reads `in` in chunks and stops once more than `maxBytes` were read (a file may grow
  /// after it was measured): the caller refuses a result longer than `maxBytes`.
  static std::string readAtMost(std::istream& in, std::uintmax_t maxBytes);
  /// "line L, column C" of byte `offset` (0-based) in `text`.
  static std::string position(const std::string& text, std::size_t offset, std::size_t* line = nullptr,
                              std::size_t* column = nullptr);

 private:
  struct SyntaxError {};
  static nlohmann::json parseOrThrow(const std::string& text, const std::string& fileName, std::size_t maxDepth,
                                     bool describeSyntax);
};

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sudodem/kernel/Diagnostics.hpp"
#include "sudodem/kernel/JsonReader.hpp"

namespace sudodem {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// The one problem `f` throws as an InputError, "file|pointer|message" ("" if none).
template <class F>
std::string problemOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    if (e.problems().size() != 1) return "several problems: " + std::string(e.what());
    const auto& p = e.problems()[0];
    return p.file + "|" + p.pointer + "|" + p.message;
  }
  return "";
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::string nested(std::size_t levels, bool objects) {
  std::string s;
  for (std::size_t i = 0; i < levels; ++i) s += objects ? "{\"a\": " : "[";
  s += "1";
  for (std::size_t i = 0; i < levels; ++i) s += objects ? "}" : "]";
  return s;
}

TEST(JsonReaderTest, ParsesLikeNlohmann) {
  const std::string text = R"({"b": [1, -2, 3.5, 1e-320, "x", null, true, {"c": {}}], "a": 18446744073709551615})";
  EXPECT_EQ(JsonReader::parse(text, "f.json"), json::parse(text));
  EXPECT_EQ(JsonReader::parse("7", "f.json"), json(7));
  // Duplicate keys: the last one wins, as with json::parse.
  EXPECT_EQ(JsonReader::parse(R"({"a": 1, "a": 2})", "f.json"), json::parse(R"({"a": 1, "a": 2})"));
}

TEST(JsonReaderTest, DepthIsLimitedWhileParsing) {
  EXPECT_EQ(JsonReader::parse(nested(JsonReader::kMaxDepth, true), "f.json"),
            json::parse(nested(JsonReader::kMaxDepth, true)));
  const std::string deeper = problemOf([] { JsonReader::parse(nested(JsonReader::kMaxDepth + 1, false), "f.json"); });
  // The 201st '[' is the 201st character.
  EXPECT_TRUE(has(deeper, "f.json:1:201||JSON nested deeper than 200 levels at line 1, column 201")) << deeper;
  EXPECT_TRUE(has(deeper, "(in /0/0/0/0/0/0/...)")) << deeper;
  // Far deeper than any stack could recurse: refused the same way, without a crash.
  const std::string huge = "{\"x\": 1,\n \"description\": " + nested(100000, true) + "}";
  const std::string p = problemOf([&] { JsonReader::parse(huge, "deep.json"); });
  EXPECT_TRUE(has(p, "deep.json:2:")) << p.substr(0, 200);
  EXPECT_TRUE(has(p, "(in /description/a/a/a/a/a/...)")) << p.substr(0, 200);
  // The limit is a parameter.
  EXPECT_NE(problemOf([] { JsonReader::parse("[[[1]]]", "f.json", 2); }), "");
  EXPECT_EQ(problemOf([] { JsonReader::parse("[[1]]", "f.json", 2); }), "");
  // Brackets inside strings do not count.
  EXPECT_EQ(problemOf([] { JsonReader::parse(R"(["[[[[[[", {"{{{{": "]]]]"}])", "f.json", 2); }), "");
}

TEST(JsonReaderTest, NumbersOutOfRangeNameTheirPosition) {
  const std::string p = problemOf([] { JsonReader::parse("{\n  \"dt\": 1e309\n}", "s.json"); });
  EXPECT_EQ(p,
            "s.json:2:9||number out of range at line 2, column 9: 1e309 is beyond the largest number a double "
            "holds (about 1.8e308)");
  EXPECT_TRUE(has(problemOf([] { JsonReader::parse("[1, -1e400]", "s.json"); }), "s.json:1:5||number out of range"));
  const std::string bigInt = "[" + std::string(400, '9') + "]";
  EXPECT_TRUE(has(problemOf([&] { JsonReader::parse(bigInt, "s.json"); }), "number out of range at line 1, column 2"));
  EXPECT_EQ(JsonReader::parse("[1e-320, 1.7e308]", "s.json")[1], 1.7e308);
}

TEST(JsonReaderTest, SyntaxErrorsKeepTheirMessage) {
  const std::string p = problemOf([] { JsonReader::parse("{\"a\": 1,\n", "t.json"); });
  EXPECT_TRUE(has(p, "t.json:2:1||invalid JSON at line 2, column 1")) << p;
  EXPECT_TRUE(has(p, "unexpected end of input")) << p;
  EXPECT_FALSE(has(p, "json.exception")) << p;
}

TEST(JsonReaderTest, ParseIfJsonTellsTextFromBadJson) {
  EXPECT_FALSE(JsonReader::parseIfJson("mat1", "--set"));
  EXPECT_FALSE(JsonReader::parseIfJson("", "--set"));
  EXPECT_EQ(*JsonReader::parseIfJson("[1, 2]", "--set"), json::array({1, 2}));
  EXPECT_NE(problemOf([] { JsonReader::parseIfJson("1e309", "--set /dt"); }), "");
  EXPECT_NE(problemOf([] { JsonReader::parseIfJson(nested(500, false), "--set /x"); }), "");
}

TEST(JsonReaderTest, OnlyRegularFilesOfBoundedSize) {
  const fs::path dir = fs::temp_directory_path() /
                       ("sudodem-jsonreader-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::create_directories(dir);
  EXPECT_TRUE(has(problemOf([&] { JsonReader::readFile(dir); }), "is a directory"));
  EXPECT_TRUE(has(problemOf([&] { JsonReader::readFile(dir / "none.json"); }), "no such scene file"));
  if (fs::exists("/dev/null")) {
    EXPECT_TRUE(has(problemOf([] { JsonReader::readFile("/dev/null"); }), "is a character device, not a regular file"));
  }
  const fs::path f = dir / "s.json";
  std::ofstream(f) << "{\"a\": [1, 2, 3]}\n";
  EXPECT_EQ(JsonReader::readFile(f)["a"].size(), 3u);
  const std::string big = problemOf([&] { JsonReader::readFile(f, 8); });
  EXPECT_TRUE(has(big, "the scene file has 17 bytes, more than the limit of 8")) << big;
  fs::remove_all(dir);
}

// Checkpoint metadata and contact states are CBOR: a crafted file (its CRCs recomputed)
// nested 100 000 deep must be refused, not overflow the stack of a recursive decoder.
TEST(JsonReaderTest, CborWithinTheDepthLimit) {
  const json doc = {{"scene", {{"dt", 1e-5}, {"bodies", json::array({1, 2, 3})}}}};
  const std::vector<std::uint8_t> bytes = json::to_cbor(doc);
  EXPECT_EQ(JsonReader::fromCbor(bytes.data(), bytes.size()), doc);

  std::vector<std::uint8_t> deep(100000, 0x81);  // an array of one element, 100 000 times
  deep.push_back(0x00);
  try {
    JsonReader::fromCbor(deep.data(), deep.size());
    ADD_FAILURE() << "a CBOR document nested 100 000 deep was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nested deeper than 200 levels"), std::string::npos) << e.what();
  }
  const std::vector<std::uint8_t> cut(bytes.begin(), bytes.end() - 3);
  EXPECT_THROW(JsonReader::fromCbor(cut.data(), cut.size()), std::runtime_error);
}

}  // namespace
}  // namespace sudodem

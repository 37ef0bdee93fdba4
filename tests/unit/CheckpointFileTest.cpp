// SPDX-License-Identifier: GPL-3.0-or-later
// The checkpoint container: exact round trip of the payload, and clear refusals of
// truncated, damaged, foreign and other-version files (InputError naming the file).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "sudodem/kernel/CheckpointFile.hpp"
#include "sudodem/kernel/Diagnostics.hpp"

namespace sudodem {
namespace {

nlohmann::json payload() {
  return {{"scene", {{"dt", 1e-5}}}, {"bodies", {{"count", 0}}},
          {"x", 0.1 + 0.2},          {"tiny", std::numeric_limits<double>::denorm_min()},
          {"negzero", -0.0},         {"big", 1.0e308}};
}

std::string refusal(const std::string& bytes) {
  try {
    CheckpointFile::decode(bytes, "state.sdck");
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().at(0).file, "state.sdck");
    return e.problems().at(0).message;
  }
  ADD_FAILURE() << "the bytes were accepted";
  return {};
}

TEST(CheckpointFile, RoundTripKeepsDoublesExact) {
  const std::string bytes = CheckpointFile::encode(payload());
  const nlohmann::json back = CheckpointFile::decode(bytes, "state.sdck");
  EXPECT_EQ(back["x"].get<double>(), 0.1 + 0.2);
  EXPECT_EQ(back["tiny"].get<double>(), std::numeric_limits<double>::denorm_min());
  EXPECT_TRUE(std::signbit(back["negzero"].get<double>()));
  EXPECT_EQ(back["big"].get<double>(), 1.0e308);
  EXPECT_EQ(CheckpointFile::encode(back), bytes);
}

TEST(CheckpointFile, TruncatedIsRefused) {
  const std::string bytes = CheckpointFile::encode(payload());
  EXPECT_NE(refusal(bytes.substr(0, bytes.size() - 1)).find("truncated"), std::string::npos);
  EXPECT_NE(refusal(bytes.substr(0, 12)).find("truncated"), std::string::npos);
}

TEST(CheckpointFile, DamagedIsRefused) {
  std::string bytes = CheckpointFile::encode(payload());
  bytes[bytes.size() - 3] = static_cast<char>(bytes[bytes.size() - 3] ^ 0x40);
  EXPECT_NE(refusal(bytes).find("damaged"), std::string::npos);
  EXPECT_NE(refusal(CheckpointFile::encode(payload()) + "x").find("unexpected bytes"), std::string::npos);
}

TEST(CheckpointFile, ForeignFileIsRefused) {
  EXPECT_NE(refusal("{\"sudodem\": 1}").find("not a SudoDEM-NG checkpoint"), std::string::npos);
  EXPECT_NE(refusal("").find("not a SudoDEM-NG checkpoint"), std::string::npos);
}

TEST(CheckpointFile, OtherFormatVersionIsRefused) {
  std::string bytes = CheckpointFile::encode(payload());
  bytes[8] = 2;  // the format version, little-endian, after the 8-byte signature
  const std::string m = refusal(bytes);
  EXPECT_NE(m.find("format version 2"), std::string::npos) << m;
}

TEST(CheckpointFile, OtherAbiIsRefused) {
  std::string bytes = CheckpointFile::encode(payload());
  bytes[12] = static_cast<char>(bytes[12] + 1);
  EXPECT_NE(refusal(bytes).find("plugin ABI"), std::string::npos);
}

}  // namespace
}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "TestKernel.hpp"
#include "sudodem/kernel/Sha256.hpp"

namespace sudodem {
namespace {

// FIPS 180-4 examples (NIST CSRC "Examples with intermediate values", SHA-256).
TEST(Sha256, EmptyString) {
  EXPECT_EQ(Sha256::ofString(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256, Abc) {
  EXPECT_EQ(Sha256::ofString("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, TwoBlockMessageOf448Bits) {
  const std::string m = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  ASSERT_EQ(m.size() * 8, 448u);
  EXPECT_EQ(Sha256::ofString(m), "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, MessageOf896Bits) {
  const std::string m =
      "abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrst"
      "u";
  ASSERT_EQ(m.size() * 8, 896u);
  EXPECT_EQ(Sha256::ofString(m), "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
}

TEST(Sha256, OneMillionTimesA) {
  EXPECT_EQ(Sha256::ofString(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, OneMillionTimesAInUnevenPieces) {
  Sha256 h;
  const std::string piece(997, 'a');
  std::size_t done = 0;
  while (done < 1000000) {
    const std::size_t take = std::min<std::size_t>(piece.size() - done % 7, 1000000 - done);
    h.update(piece.data(), take);
    done += take;
  }
  EXPECT_EQ(h.hexDigest(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PaddingBoundaries) {
  // Lengths around the 56-byte padding limit and the 64-byte block (values from coreutils sha256sum).
  EXPECT_EQ(Sha256::ofString(std::string(55, 'a')), "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  EXPECT_EQ(Sha256::ofString(std::string(56, 'a')), "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
  EXPECT_EQ(Sha256::ofString(std::string(63, 'a')), "7d3e74a05d7db15bce4ad9ec0658ea98e3f06eeecf16b4c6fff2da457ddc2f34");
  EXPECT_EQ(Sha256::ofString(std::string(64, 'a')), "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
  EXPECT_EQ(Sha256::ofString(std::string(119, 'a')),
            "31eba51c313a5c08226adf18d4a359cfdfd8d2e816b13f4af952f7ea6584dcfb");
}

TEST(Sha256, DigestBytesMatchTheHex) {
  Sha256 h;
  h.update("abc", 3);
  const auto d = h.digest();
  EXPECT_EQ(d[0], 0xba);
  EXPECT_EQ(d[1], 0x78);
  EXPECT_EQ(d[31], 0xad);
}

TEST(Sha256, OfFile) {
  const auto dir = test::freshTempDir("unit-sha256");
  const auto file = dir / "data.bin";
  {
    std::ofstream out(file, std::ios::binary);
    out << std::string(100000, 'x') << "abc";
  }
  EXPECT_EQ(Sha256::ofFile(file), Sha256::ofString(std::string(100000, 'x') + "abc"));
  EXPECT_EQ(Sha256::ofFile(dir / "missing.bin"), "");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
// The checkpoint file: an exact round trip of a state with contacts, and refusals
// (InputError naming the file) of every kind of damage: each header field altered,
// truncation, flipped bits in the data, sizes that claim more than the file holds (refused
// before anything of that size is allocated), states a run must not start from (dt <= 0,
// non-finite positions), another format version or a newer ABI minor.

#include <gtest/gtest.h>
#include <zlib.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "TestKernel.hpp"
#include "sudodem/Abi.hpp"
#include "sudodem/kernel/CheckpointFile.hpp"
#include "sudodem/kernel/Diagnostics.hpp"

namespace sudodem {
namespace {

using nlohmann::json;

/// 8 spheres of tests/checkpoint/spheres-pile.json in a box after 60 steps: every body
/// array and contacts with history.
std::unique_ptr<Simulation> smallPile(const std::string& name) {
  json doc = test::readSourceScene("tests/checkpoint/spheres-pile.json");
  doc["variables"]["N"] = 2;
  doc["bodies"][5]["counts"] = {2, 2, 2};
  doc["engines"].erase(doc["engines"].size() - 1);  // no recorder file
  auto sim = test::loadScene(doc, name);
  sim->maxSteps = 60;
  sim->run();
  return sim;
}

const std::string& pileBytes() {
  static const std::string bytes = [] {
    auto sim = smallPile("checkpoint-file-pile");
    return CheckpointFile::encode(*sim);
  }();
  return bytes;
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

template <class T>
void poke(std::string& b, std::size_t at, T v) {
  std::memcpy(b.data() + at, &v, sizeof v);
}
/// Makes the header's CRC-32 (bytes 60-63, over bytes 0-59) match again: what a header
/// altered on purpose rather than by damage looks like.
void resealHeader(std::string& b) {
  poke<std::uint32_t>(b, 60, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(b.data()), 60)));
}

/// A checkpoint container around the raw stream `raw` (one stored chunk), written from the
/// format's description: for streams no writer would produce.
std::string container(const std::string& raw) {
  std::string b(CheckpointFile::kHeaderSize, '\0');
  std::memcpy(b.data(), "SDCK\r\n\x1a\n", 8);
  poke<std::uint32_t>(b, 8, CheckpointFile::kFormatVersion);
  poke<std::uint32_t>(b, 12, kernelAbiMajor());
  poke<std::uint32_t>(b, 16, kernelAbiMinor());
  poke<std::uint32_t>(b, 20, 1u << 20);
  poke<std::uint64_t>(b, 24, CheckpointFile::kHeaderSize + 12 + raw.size());
  poke<std::uint64_t>(b, 32, raw.size());
  poke<std::uint64_t>(b, 40, 1);
  resealHeader(b);
  std::string head(12, '\0');
  poke<std::uint32_t>(head, 0, static_cast<std::uint32_t>(raw.size()));
  poke<std::uint32_t>(head, 4, static_cast<std::uint32_t>(raw.size()) | 0x80000000u);
  uLong crc = crc32(0, reinterpret_cast<const Bytef*>(head.data()), 8);
  crc = crc32(crc, reinterpret_cast<const Bytef*>(raw.data()), static_cast<uInt>(raw.size()));
  poke<std::uint32_t>(head, 8, static_cast<std::uint32_t>(crc));
  return b + head + raw;
}
std::string streamWithMeta(const json& meta, std::uint64_t claimedLength = 0) {
  const auto cbor = json::to_cbor(meta);
  std::string raw(8, '\0');
  poke<std::uint64_t>(raw, 0, claimedLength != 0 ? claimedLength : cbor.size());
  raw.append(reinterpret_cast<const char*>(cbor.data()), cbor.size());
  return raw;
}

TEST(CheckpointFile, RoundTripRestoresTheStateExactly) {
  auto sim = smallPile("checkpoint-roundtrip");
  ASSERT_GT(sim->scene.contacts.size(), 8u);
  const std::string bytes = CheckpointFile::encode(*sim);
  const json ck = CheckpointFile::decode(bytes, "state.sdck");
  auto back = test::stagedKernel().resume(ck, "state.sdck");
  back->scene.outputDir = sim->scene.outputDir;
  back->setup();  // engines take their saved state in setup() (the collider's references)
  ASSERT_EQ(back->scene.bodies.size(), sim->scene.bodies.size());
  ASSERT_EQ(back->scene.contacts.size(), sim->scene.contacts.size());
  EXPECT_EQ(std::memcmp(back->scene.bodies.pos.data(), sim->scene.bodies.pos.data(),
                        sim->scene.bodies.size() * sizeof(Vector3r)),
            0);
  // Written again, the restored state gives the same bytes: nothing was lost or rounded.
  const std::string again = CheckpointFile::encode(*back);
  if (again != bytes) {
    const json ck2 = CheckpointFile::decode(again, "again.sdck");
    for (auto it = ck.begin(); it != ck.end(); ++it)
      EXPECT_EQ(ck2.at(it.key()), it.value()) << "checkpoint part '" << it.key() << "' differs";
    ADD_FAILURE() << "the restored state is written differently";
  }
}

TEST(CheckpointFile, EveryHeaderFieldIsChecked) {
  const std::string& good = pileBytes();
  for (std::size_t at = 0; at < CheckpointFile::kHeaderSize; ++at) {
    for (int bit : {0, 7}) {
      std::string b = good;
      b[at] = static_cast<char>(b[at] ^ (1 << bit));
      SCOPED_TRACE("byte " + std::to_string(at) + " bit " + std::to_string(bit));
      EXPECT_FALSE(refusal(b).empty());
    }
  }
}

TEST(CheckpointFile, TruncatedIsRefused) {
  const std::string& good = pileBytes();
  EXPECT_NE(refusal(good.substr(0, 5)).find("not a SudoDEM-NG checkpoint"), std::string::npos);
  for (std::size_t cut : {std::size_t{8}, std::size_t{40}, std::size_t{63}, std::size_t{64}, std::size_t{70},
                          good.size() / 3, good.size() / 2, good.size() - 1}) {
    SCOPED_TRACE("cut at " + std::to_string(cut));
    EXPECT_NE(refusal(good.substr(0, cut)).find("truncated"), std::string::npos);
  }
  EXPECT_NE(refusal(good + "x").find("1 unexpected bytes"), std::string::npos);
}

TEST(CheckpointFile, FlippedDataBitsAreRefused) {
  const std::string& good = pileBytes();
  for (std::size_t at : {CheckpointFile::kHeaderSize, CheckpointFile::kHeaderSize + 5, CheckpointFile::kHeaderSize + 11,
                         CheckpointFile::kHeaderSize + 20, good.size() / 2, good.size() - 1}) {
    std::string b = good;
    b[at] = static_cast<char>(b[at] ^ 0x10);
    SCOPED_TRACE("byte " + std::to_string(at));
    EXPECT_NE(refusal(b).find("damaged"), std::string::npos);
  }
}

TEST(CheckpointFile, SizeBombsAreRefusedBeforeAllocating) {
  // The pile is simulated once per process (slow in a sanitizer build): not part of the
  // time the refusals may take.
  std::string b = pileBytes();
  const auto t0 = std::chrono::steady_clock::now();
  // A resealed header claiming 16 GB of data in a file of a few kB.
  poke<std::uint64_t>(b, 32, std::uint64_t{16} << 30);
  resealHeader(b);
  EXPECT_NE(refusal(b).find("damaged"), std::string::npos);
  // A chunk size of 4 GB, a billion chunks.
  b = pileBytes();
  poke<std::uint32_t>(b, 20, 0xffffffffu);
  resealHeader(b);
  EXPECT_NE(refusal(b).find("chunk size"), std::string::npos);
  b = pileBytes();
  poke<std::uint64_t>(b, 40, std::uint64_t{1} << 30);
  resealHeader(b);
  EXPECT_NE(refusal(b).find("damaged"), std::string::npos);
  // Well-formed containers whose stream claims a terabyte of metadata, 10^12 bodies or
  // contacts.
  EXPECT_NE(refusal(container(streamWithMeta({{"x", 1}}, std::uint64_t{1} << 40))).find("metadata claims"),
            std::string::npos);
  const json meta = {{"scene", json::object()},
                     {"header", json::object()},
                     {"bodies", {{"count", 1000000000000ULL}, {"shapes", json::array()}}},
                     {"contacts", {{"count", 0}}}};
  EXPECT_NE(refusal(container(streamWithMeta(meta))).find("bodies cannot be in"), std::string::npos);
  json meta2 = meta;
  meta2["bodies"]["count"] = 0;
  meta2["contacts"]["count"] = 1000000000000ULL;
  EXPECT_NE(refusal(container(streamWithMeta(meta2))).find("contacts cannot be in"), std::string::npos);
  // Allocating (and zero-filling) any of the claimed sizes would take far longer.
#if defined(__SANITIZE_ADDRESS__)
  constexpr double kLimit = 30.0;
#else
  constexpr double kLimit = 5.0;
#endif
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), kLimit);
}

TEST(CheckpointFile, StatesARunMustNotStartFromAreRefused) {
  auto sim = smallPile("checkpoint-invalid-state");
  const Real dt = sim->scene.dt;
  sim->scene.dt = -1;
  std::string m = refusal(CheckpointFile::encode(*sim));
  EXPECT_NE(m.find("dt = -1 is not a positive finite number"), std::string::npos) << m;
  sim->scene.dt = std::numeric_limits<Real>::quiet_NaN();
  EXPECT_NE(refusal(CheckpointFile::encode(*sim)).find("dt = nan"), std::string::npos);
  sim->scene.dt = dt;
  sim->scene.bodies.pos[6].y() = std::numeric_limits<Real>::quiet_NaN();
  m = refusal(CheckpointFile::encode(*sim));
  EXPECT_NE(m.find("body 6: its pos ("), std::string::npos) << m;
  EXPECT_NE(m.find("nan"), std::string::npos) << m;
  sim->scene.bodies.pos[6].y() = 0;
  sim->scene.bodies.mass[7] = -2;
  m = refusal(CheckpointFile::encode(*sim));
  EXPECT_NE(m.find("body 7: its mass (-2) is negative"), std::string::npos) << m;
  sim->scene.bodies.mass[7] = 1;
  sim->scene.bodies.vel[5].x() = std::numeric_limits<Real>::infinity();
  EXPECT_NE(refusal(CheckpointFile::encode(*sim)).find("body 5: its vel (inf"), std::string::npos);
}

TEST(CheckpointFile, OtherFormatVersionIsRefused) {
  std::string b = pileBytes();
  poke<std::uint32_t>(b, 8, 1);
  const std::string m = refusal(b);
  EXPECT_NE(m.find("format version 1; this program reads version 2"), std::string::npos) << m;
}

TEST(CheckpointFile, AbiIsChecked) {
  std::string b = pileBytes();
  poke<std::uint32_t>(b, 12, kernelAbiMajor() + 1);
  resealHeader(b);
  EXPECT_NE(refusal(b).find("plugin ABI"), std::string::npos);
  // A newer minor may hold state this kernel does not know: refused. An older one is read.
  b = pileBytes();
  poke<std::uint32_t>(b, 16, kernelAbiMinor() + 1);
  resealHeader(b);
  EXPECT_NE(refusal(b).find("newer than this kernel's"), std::string::npos);
  if (kernelAbiMinor() > 0) {
    b = pileBytes();
    poke<std::uint32_t>(b, 16, kernelAbiMinor() - 1);
    resealHeader(b);
    EXPECT_NO_THROW(CheckpointFile::decode(b, "state.sdck"));
  }
  // Without resealing, a flipped minor is damage.
  b = pileBytes();
  b[16] = static_cast<char>(b[16] ^ 1);
  EXPECT_NE(refusal(b).find("header fails its CRC-32"), std::string::npos);
}

TEST(CheckpointFile, ForeignFileIsRefused) {
  EXPECT_NE(refusal("{\"sudodem\": 1}").find("not a SudoDEM-NG checkpoint"), std::string::npos);
  EXPECT_NE(refusal("").find("not a SudoDEM-NG checkpoint"), std::string::npos);
  EXPECT_NE(refusal(std::string(4096, '\0')).find("not a SudoDEM-NG checkpoint"), std::string::npos);
}

}  // namespace
}  // namespace sudodem

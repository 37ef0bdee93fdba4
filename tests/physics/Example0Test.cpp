// SPDX-License-Identifier: GPL-3.0-or-later
// The seed's example 0 (a sphere dropped from z = 10 m onto a wall, damping 0.1) against the
// table printed in the SudoDEM user guide (tests/physics/data/example0-data.dat, copied from
// shared/reference). Acceptance: the first seven rows to 1e-9 m.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "TestKernel.hpp"

namespace sudodem::test {
namespace {

std::vector<std::vector<double>> readTable(const std::filesystem::path& p, std::string* header) {
  std::ifstream in(p);
  std::vector<std::vector<double>> rows;
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (first) {
      first = false;
      if (header) *header = line;
      continue;
    }
    std::istringstream s(line);
    std::vector<double> row;
    double v;
    while (s >> v) row.push_back(v);
    if (!row.empty()) rows.push_back(row);
  }
  return rows;
}

TEST(Example0, FirstSevenRowsMatchTheSeedTable) {
  auto doc = readSourceScene("scenes/example0-freefall.json");
  doc["run"] = {{"iterations", 70001}};  // the seventh row is written at iter 70000
  auto sim = loadScene(doc, "example0");
  sim->run();
  sim->finish();
  std::string header, refHeader;
  const auto rows = readTable(sim->scene.outputDir / "data.dat", &header);
  const auto ref =
      readTable(std::filesystem::path(SUDODEM_TEST_DATA_DIR) / "physics/data/example0-data.dat", &refHeader);
  ASSERT_EQ(ref.size(), 7u);
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(header, refHeader);
  for (std::size_t r = 0; r < ref.size(); ++r) {
    ASSERT_EQ(rows[r].size(), 4u) << "row " << r;
    EXPECT_EQ(rows[r][0], ref[r][0]) << "iteration of row " << r;
    for (std::size_t c = 1; c < 4; ++c) EXPECT_NEAR(rows[r][c], ref[r][c], 1e-9) << "row " << r << " column " << c;
  }
}

}  // namespace
}  // namespace sudodem::test

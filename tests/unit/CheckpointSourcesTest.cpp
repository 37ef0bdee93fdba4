// SPDX-License-Identifier: GPL-3.0-or-later
// Where a checkpoint is read from and how it is written: devices, FIFOs and directories
// are refused at once (never read until memory runs out); a write goes through a temporary
// that an aborted writer removes and a later writer removes when its process died.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>

#include "TestKernel.hpp"
#include "sudodem/kernel/AtomicFile.hpp"
#include "sudodem/kernel/CheckpointFile.hpp"
#include "sudodem/kernel/Diagnostics.hpp"

namespace sudodem {
namespace {

namespace fs = std::filesystem;

std::string readRefusal(const fs::path& p) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string m;
  try {
    CheckpointFile::read(p);
    ADD_FAILURE() << p << " was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().at(0).file, p.string());
    m = e.problems().at(0).message;
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0) << p;
  return m;
}

TEST(CheckpointSources, SpecialFilesAreRefusedWithoutReading) {
  for (const char* dev : {"/dev/zero", "/dev/urandom", "/dev/null"}) {
    if (!fs::exists(dev)) continue;
    EXPECT_NE(readRefusal(dev).find("not a regular file"), std::string::npos) << dev;
  }
  const fs::path dir = test::freshTempDir("checkpoint-sources");
  const fs::path fifo = dir / "pipe.sdck";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(readRefusal(fifo).find("not a regular file"), std::string::npos);
  EXPECT_NE(readRefusal(dir).find("is a directory"), std::string::npos);
  EXPECT_NE(readRefusal(dir / "missing.sdck").find("no such checkpoint file"), std::string::npos);
  std::ofstream(dir / "empty.sdck").close();
  EXPECT_NE(readRefusal(dir / "empty.sdck").find("not a SudoDEM-NG checkpoint"), std::string::npos);
}

pid_t deadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST(CheckpointSources, StaleTemporariesOfDeadWritersAreRemoved) {
  const fs::path dir = test::freshTempDir("checkpoint-stale-tmp");
  const std::string dead = std::to_string(deadPid()), alive = std::to_string(::getppid());
  for (const std::string& name : {"ckpt.sdck.tmp." + dead, "ckpt-100.sdck.tmp." + dead, "ckpt.sdck.tmp." + alive,
                                  "data.txt.tmp." + dead, std::string("ckpt.sdck.tmp.12x")}) {
    std::ofstream(dir / name) << "half a file";
  }
  writeFileAtomically(dir / "ckpt-200.sdck", "whole");
  EXPECT_FALSE(fs::exists(dir / ("ckpt.sdck.tmp." + dead)));
  EXPECT_FALSE(fs::exists(dir / ("ckpt-100.sdck.tmp." + dead)));
  // A live process's temporary, another kind of file, a name that is not ours: kept.
  EXPECT_TRUE(fs::exists(dir / ("ckpt.sdck.tmp." + alive)));
  EXPECT_TRUE(fs::exists(dir / ("data.txt.tmp." + dead)));
  EXPECT_TRUE(fs::exists(dir / "ckpt.sdck.tmp.12x"));
  EXPECT_TRUE(fs::exists(dir / "ckpt-200.sdck"));
}

TEST(CheckpointSources, AnAbortedWriteLeavesNothing) {
  const fs::path dir = test::freshTempDir("checkpoint-aborted");
  {
    AtomicFile f(dir / "x.sdck");
    f.write("half", 4);
  }  // destroyed without commit(), as when an exception unwinds through a writer
  EXPECT_TRUE(fs::is_empty(dir));
  writeFileAtomically(dir / "x.sdck", "old");
  {
    AtomicFile f(dir / "x.sdck");
    f.write("new but unfinished", 18);
  }
  std::ifstream in(dir / "x.sdck");
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace sudodem

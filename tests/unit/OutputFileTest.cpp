// SPDX-License-Identifier: GPL-3.0-or-later
// The engines' data-file service: the header once, resume truncation to the checkpointed
// length, rows a reader sees before the file is closed, errors that name the path and the
// reason, and whole-file replacement.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sudodem/OutputFile.hpp"

namespace sudodem {
namespace {

namespace fs = std::filesystem;

class OutputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("sudodem-outputfile-" + std::to_string(::getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  static std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  /// The message of the runtime_error `f` throws ("" and a failure if it throws none).
  template <class F>
  static std::string errorOf(F&& f) {
    try {
      f();
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error was thrown";
    return {};
  }

  fs::path dir;
};

TEST_F(OutputFileTest, HeaderIsWrittenOnlyIntoAnEmptyFile) {
  const fs::path p = dir / "a.dat";
  OutputFile f("Test");
  f.open(p, OutputFile::Mode::Truncate, "iter x");
  f.write("1 2\n");
  f.close();
  EXPECT_EQ(read(p), "iter x\n1 2\n");
  EXPECT_EQ(f.length(), 11);

  f.open(p, OutputFile::Mode::Append, "iter x");
  EXPECT_EQ(f.length(), 11);
  f.write("3 4\n");
  f.close();
  EXPECT_EQ(read(p), "iter x\n1 2\n3 4\n");

  f.open(p, OutputFile::Mode::Truncate, "iter x");
  f.close();
  EXPECT_EQ(read(p), "iter x\n");

  f.open(p, OutputFile::Mode::Truncate);
  f.close();
  EXPECT_EQ(read(p), "");
}

TEST_F(OutputFileTest, OpenCreatesMissingParentDirectories) {
  const fs::path p = dir / "deep" / "er" / "b.dat";
  OutputFile f;
  f.open(p, OutputFile::Mode::Truncate, "h");
  f.close();
  EXPECT_EQ(read(p), "h\n");
  EXPECT_EQ(f.path(), p);
}

TEST_F(OutputFileTest, ResumeCutsTheFileBackToTheCheckpointedLength) {
  const fs::path p = dir / "r.dat";
  OutputFile f("Test");
  f.open(p, OutputFile::Mode::Truncate, "h");
  f.write("1\n");
  f.write("2\n");
  const long long atCheckpoint = f.length();
  f.write("3\n");  // written after the checkpoint: the resumed run writes it again
  f.write("4\n");
  f.close();
  ASSERT_EQ(read(p), "h\n1\n2\n3\n4\n");

  OutputFile g("Test");
  g.resume(p, atCheckpoint, "h");
  EXPECT_EQ(g.length(), atCheckpoint);
  EXPECT_EQ(read(p), "h\n1\n2\n");
  g.write("3\n");
  g.close();
  EXPECT_EQ(read(p), "h\n1\n2\n3\n");
  EXPECT_EQ(g.length(), atCheckpoint + 2);
}

TEST_F(OutputFileTest, ResumeToNothingWritesTheHeaderAgain) {
  const fs::path p = dir / "z.dat";
  std::ofstream(p) << "old rows\n";
  OutputFile f;
  f.resume(p, 0, "h");
  f.close();
  EXPECT_EQ(read(p), "h\n");
}

TEST_F(OutputFileTest, ResumeRefusesAMissingOrShorterFile) {
  const fs::path p = dir / "short.dat";
  OutputFile f("Recorder");
  std::string m = errorOf([&] { f.resume(p, 10); });
  EXPECT_NE(m.find("Recorder: cannot resume '" + p.string() + "'"), std::string::npos) << m;
  EXPECT_NE(m.find("is missing"), std::string::npos) << m;

  std::ofstream(p) << "abc";
  m = errorOf([&] { f.resume(p, 10); });
  EXPECT_NE(m.find("expects 10 bytes"), std::string::npos) << m;
  EXPECT_NE(m.find("has 3"), std::string::npos) << m;
  EXPECT_FALSE(f.isOpen());
  EXPECT_EQ(read(p), "abc");  // a refused resume leaves the file alone
}

TEST_F(OutputFileTest, ErrorsNameThePathAndTheReason) {
  std::ofstream(dir / "plain") << "x";
  const fs::path p = dir / "plain" / "c.dat";
  OutputFile f("Recorder");
  const std::string m = errorOf([&] { f.open(p, OutputFile::Mode::Truncate, "h"); });
  EXPECT_EQ(m, "Recorder: cannot open '" + p.string() + "' for writing: Not a directory");
  EXPECT_FALSE(f.isOpen());

  OutputFile anonymous;
  const std::string d = errorOf([&] { anonymous.open(dir, OutputFile::Mode::Append); });
  EXPECT_EQ(d, "cannot open '" + dir.string() + "' for writing: Is a directory");
}

TEST_F(OutputFileTest, WrittenRowsAreVisibleBeforeTheFileIsClosed) {
  const fs::path p = dir / "v.dat";
  OutputFile f;
  f.open(p, OutputFile::Mode::Truncate, "h");
  f.write("1 2 3\n");
  // Another reader (a user's tail -f, a killed run's survivor) sees the row already.
  EXPECT_EQ(read(p), "h\n1 2 3\n");
  EXPECT_TRUE(f.isOpen());
}

TEST_F(OutputFileTest, WriteFailureNamesThePath) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full to fill";
  OutputFile f("Test");
  f.open("/dev/full", OutputFile::Mode::Append);
  const std::string m = errorOf([&] { f.write("row\n"); });
  EXPECT_EQ(m, "Test: cannot write to '/dev/full': No space left on device");
}

TEST_F(OutputFileTest, ReplaceSwapsTheWholeFile) {
  const fs::path p = dir / "series.pvd";
  std::ofstream(p) << "old";
  OutputFile f("Test");
  f.replace(p, "new content\n");
  EXPECT_EQ(read(p), "new content\n");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);  // no temporary left behind
  const std::string m = errorOf([&] { f.replace(dir / "none" / "x.pvd", "y"); });
  EXPECT_NE(m.find("Test: cannot write " + (dir / "none" / "x.pvd").string()), std::string::npos) << m;
}

TEST_F(OutputFileTest, RelativePathsResolveUnderTheOutputDirectory) {
  EXPECT_EQ(OutputFile::resolve("a/b.dat", "out/x"), fs::path("out/x/a/b.dat"));
  EXPECT_EQ(OutputFile::resolve("/abs/b.dat", "out/x"), fs::path("/abs/b.dat"));
  EXPECT_EQ(OutputFile::resolve("b.dat", ""), fs::path("b.dat"));
}

TEST_F(OutputFileTest, MovedFileKeepsWriting) {
  const fs::path p = dir / "m.dat";
  OutputFile a("Test");
  a.open(p, OutputFile::Mode::Truncate, "h");
  OutputFile b(std::move(a));
  b.write("1\n");
  b.close();
  EXPECT_EQ(read(p), "h\n1\n");
}

}  // namespace
}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "sudodem/ParamError.hpp"
#include "sudodem/kernel/Diagnostics.hpp"

namespace sudodem {
namespace {

TEST(Diagnostics, EditDistance) {
  EXPECT_EQ(editDistance("", ""), 0u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("abc", ""), 3u);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(editDistance("sitting", "kitten"), 3u);
  EXPECT_EQ(editDistance("flaw", "lawn"), 2u);
  EXPECT_EQ(editDistance("verletDis", "verletDist"), 1u);
  EXPECT_EQ(editDistance("damping", "dampnig"), 2u);  // a transposition is two edits
  EXPECT_EQ(editDistance("same", "same"), 0u);
}

TEST(Diagnostics, EditDistanceIgnoresCase) {
  EXPECT_EQ(editDistance("ABC", "abc"), 0u);
  EXPECT_EQ(editDistance("NewtonIntegrator", "newtonintegrator"), 0u);
  EXPECT_EQ(editDistance("Kn", "kN"), 0u);
}

TEST(Diagnostics, NearestNamesFindsTyposClosestFirst) {
  const std::vector<std::string> keys = {"label", "dead", "verletDist", "bounders"};
  EXPECT_EQ(nearestNames("verletDis", keys), (std::vector<std::string>{"verletDist"}));
  EXPECT_TRUE(nearestNames("frobnicate", keys).empty());

  // Distances from "damp": dump 1, camp 1, damping 3 (but it contains "damp"), xyz 4.
  const std::vector<std::string> c = {"damping", "dump", "xyz", "camp"};
  EXPECT_EQ(nearestNames("damp", c), (std::vector<std::string>{"dump", "camp", "damping"}));
  EXPECT_EQ(nearestNames("damp", c, 2), (std::vector<std::string>{"dump", "camp"}));
  EXPECT_EQ(nearestNames("damp", c, 1), (std::vector<std::string>{"dump"}));
}

TEST(Diagnostics, NearestNamesMatchesAPrefixOfALongName) {
  const std::vector<std::string> engines = {"ForceResetter", "NewtonIntegrator", "InteractionLoop"};
  EXPECT_EQ(nearestNames("Newton", engines), (std::vector<std::string>{"NewtonIntegrator"}));
  EXPECT_EQ(nearestNames("newtonintegrator", engines), (std::vector<std::string>{"NewtonIntegrator"}));
}

TEST(Diagnostics, DidYouMean) {
  EXPECT_EQ(didYouMean("verletDis", {"label", "verletDist"}), " did you mean 'verletDist'?");
  EXPECT_EQ(didYouMean("damp", {"dump", "camp"}), " did you mean 'dump' or 'camp'?");
  EXPECT_EQ(didYouMean("damp", {"dump", "camp", "damping"}), " did you mean 'dump', 'camp' or 'damping'?");
  EXPECT_EQ(didYouMean("frobnicate", {"label", "verletDist"}), "");
  EXPECT_EQ(didYouMean("x", {}), "");
}

TEST(Diagnostics, JoinNames) {
  EXPECT_EQ(joinNames({}), "");
  EXPECT_EQ(joinNames({"a"}), "a");
  EXPECT_EQ(joinNames({"a", "b", "c"}), "a, b, c");
  EXPECT_EQ(joinNames({"a", "b"}, "|"), "a|b");
}

TEST(Diagnostics, PointerEscapeFollowsRfc6901) {
  EXPECT_EQ(pointerEscape("verletDist"), "verletDist");
  EXPECT_EQ(pointerEscape("a/b"), "a~1b");
  EXPECT_EQ(pointerEscape("a~b"), "a~0b");
  EXPECT_EQ(pointerEscape("~1"), "~01");  // '~' first, so this does not read back as '/'
  EXPECT_EQ(pointerEscape("/~/"), "~1~0~1");
  EXPECT_EQ(pointerEscape(""), "");
}

TEST(Diagnostics, ProblemFormat) {
  EXPECT_EQ((Problem{"scene.json", "/engines/2/verletDist", "too big"}).format(),
            "error: scene.json:/engines/2/verletDist: too big");
  EXPECT_EQ((Problem{"scene.json", "", "missing key"}).format(), "error: scene.json: missing key");
  EXPECT_EQ((Problem{"", "/dt", "negative"}).format(), "error: <input>:/dt: negative");
  EXPECT_EQ((Problem{"", "", "bad"}).format(), "error: <input>: bad");
}

TEST(Diagnostics, CollectsEveryProblemAndThrowsThemTogether) {
  Diagnostics d("s.json");
  EXPECT_TRUE(d.ok());
  EXPECT_NO_THROW(d.throwIfAny());
  d.error("/a", "first");
  d.error("/b", "second");
  EXPECT_FALSE(d.ok());
  ASSERT_EQ(d.problems().size(), 2u);
  EXPECT_EQ(d.problems()[0].file, "s.json");
  try {
    d.throwIfAny();
    FAIL() << "throwIfAny must throw when there are problems";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 2u);
    EXPECT_EQ(e.problems()[1].pointer, "/b");
    EXPECT_STREQ(e.what(), "error: s.json:/a: first\nerror: s.json:/b: second");
  }
}

TEST(Diagnostics, RepointMovesOnlyNewProblemsAtTheOldPointer) {
  Diagnostics d;
  d.error("/x/type", "before");
  const std::size_t mark = d.problems().size();
  d.error("/x/type", "after");
  d.error("/x/other", "elsewhere");
  d.repoint(mark, "/x/type", "/x/generate");
  EXPECT_EQ(d.problems()[0].pointer, "/x/type");
  EXPECT_EQ(d.problems()[1].pointer, "/x/generate");
  EXPECT_EQ(d.problems()[2].pointer, "/x/other");
}

TEST(Diagnostics, InputErrorFromOneProblem) {
  const InputError e("f.json", "/p", "msg");
  ASSERT_EQ(e.problems().size(), 1u);
  EXPECT_EQ(e.problems()[0].file, "f.json");
  EXPECT_STREQ(e.what(), "error: f.json:/p: msg");
}

TEST(Diagnostics, UnknownNameMessage) {
  EXPECT_EQ(unknownNameMessage("unknown parameter", "dampng", " of NewtonIntegrator", {"damping", "label"}),
            "unknown parameter 'dampng' of NewtonIntegrator; did you mean 'damping'? (valid: damping, label)");
  EXPECT_EQ(unknownNameMessage("no engine is labelled", "zz", "", {"servo"}, "engine labels"),
            "no engine is labelled 'zz' (engine labels: servo)");
  EXPECT_EQ(unknownNameMessage("no engine is labelled", "zz", "", {}, "engine labels", "(no engine has a label)"),
            "no engine is labelled 'zz' (no engine has a label)");
  // Suggested from more names than are listed.
  EXPECT_EQ(unknownNameMessage("unknown name", "sine", " in expression \"sine(x)\"", {"x", "sin"},
                               std::vector<std::string>{"x"}, "variables"),
            "unknown name 'sine' in expression \"sine(x)\"; did you mean 'sin'? (variables: x)");
  EXPECT_EQ(unknownNameMessage("unknown type", "Sphere", "", {"Spheres"}, std::vector<std::string>{}, "",
                               "(--list shows every type)"),
            "unknown type 'Sphere'; did you mean 'Spheres'? (--list shows every type)");
}

TEST(Diagnostics, ReportExceptionMapsEachKindOnce) {
  Diagnostics d("s.json");
  EXPECT_TRUE(reportException(d, "/engines/2", "Recorder", ParamError("/columns/1", "bad column")));
  EXPECT_TRUE(reportException(d, "/engines/3", "Law", std::invalid_argument("bad value")));
  EXPECT_TRUE(reportException(d, "/engines/4", "", InputError("other.json", "/x", "inner")));
  EXPECT_FALSE(reportException(d, "/engines/5", "Recorder", std::runtime_error("cannot open")));
  EXPECT_TRUE(reportException(d, "/engines/5", "Recorder", std::runtime_error("cannot open"), RuntimeErrors::AsInput));
  EXPECT_FALSE(reportException(d, "/engines/6", "X", std::logic_error("a bug"), RuntimeErrors::AsInput));
  ASSERT_EQ(d.problems().size(), 4u);
  EXPECT_EQ(d.problems()[0].format(), "error: s.json:/engines/2/columns/1: Recorder: bad column");
  EXPECT_EQ(d.problems()[1].format(), "error: s.json:/engines/3: Law: bad value");
  EXPECT_EQ(d.problems()[2].format(), "error: s.json:/engines/4/x: inner");
  EXPECT_EQ(d.problems()[3].format(), "error: s.json:/engines/5: Recorder: cannot open");
}

TEST(Diagnostics, ReportFatalGivesTheExitStatus) {
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(reportFatal(InputError(std::vector<Problem>{{"a.json", "/x", "one"}, {"a.json", "/y", "two"}})), 2);
  EXPECT_EQ(reportFatal(std::runtime_error("disk on fire")), 1);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "error: a.json:/x: one\nerror: a.json:/y: two\nerror: disk on fire\n");
}

}  // namespace
}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
// The plugin loader against the fixture plugins of tests/unit/fixtures, built into
// ${SUDODEM_FIXTURE_DIR}/<case>/ (see fixtures/CMakeLists.txt).
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "Fakes.hpp"
#include "TestKernel.hpp"
#include "sudodem/Abi.hpp"
#include "sudodem/kernel/ComponentFactory.hpp"
#include "sudodem/kernel/Kernel.hpp"
#include "sudodem/kernel/Sha256.hpp"

namespace sudodem {
namespace {

namespace fs = std::filesystem;
using fakes::contains;
using nlohmann::json;

fs::path fixtureDir(const std::string& which) { return fs::path(SUDODEM_FIXTURE_DIR) / which; }

std::string kernelAbi() { return std::to_string(kernelAbiMajor()) + "." + std::to_string(kernelAbiMinor()); }

/// The one InputError of loading `dirs`, or a failure.
InputError loadError(Kernel& k, const std::vector<fs::path>& dirs) {
  try {
    k.loadPlugins(dirs);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "loading the plugins should have failed";
  return InputError("", "", "");
}

std::map<std::string, std::string> buildKeyFields(const std::string& key) {
  std::map<std::string, std::string> out;
  std::size_t start = 0;
  while (start < key.size()) {
    std::size_t end = key.find(';', start);
    if (end == std::string::npos) end = key.size();
    const std::string item = key.substr(start, end - start);
    const auto eq = item.find('=');
    out[item.substr(0, eq)] = eq == std::string::npos ? "" : item.substr(eq + 1);
    start = end + 1;
  }
  return out;
}

TEST(PluginLoader, FixturesWereBuilt) {
  for (const char* f : {"good/libsudodem_fixture-good.so", "abi-major/libsudodem_fixture-abimajor.so",
                        "abi-minor/libsudodem_fixture-abiminor.so", "build-key/libsudodem_fixture-buildkey.so",
                        "no-manifest/libsudodem_nomanifest.so", "duplicate/libsudodem_fixture-dup-a.so",
                        "duplicate/libsudodem_fixture-dup-b.so", "shadow/libsudodem_fixture-good.so"}) {
    EXPECT_TRUE(fs::exists(fs::path(SUDODEM_FIXTURE_DIR) / f)) << f;
  }
}

TEST(PluginLoader, GoodPluginLoadsWithItsRecord) {
  Kernel k;
  k.loadPlugins({fixtureDir("good")});
  ASSERT_EQ(k.plugins().loaded().size(), 1u);
  const PluginRecord* r = k.plugins().find("fixture-good");
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->name, "fixture-good");
  EXPECT_EQ(r->version, "1.2.3");
  EXPECT_EQ(r->vcsId, kernelVcsId()) << "the fixture is built from the same tree as the kernel";
  EXPECT_FALSE(r->vcsId.empty());
  EXPECT_EQ(r->description, "fixture plugin for the kernel's plugin-loader tests");
  EXPECT_EQ(r->buildKey, kernelBuildKey());
  EXPECT_EQ(r->abiMajor, kernelAbiMajor());
  EXPECT_EQ(r->abiMinor, kernelAbiMinor());
  EXPECT_TRUE(r->file.is_absolute());
  EXPECT_EQ(fs::canonical(r->file), fs::canonical(fixtureDir("good") / "libsudodem_fixture-good.so"));
  ASSERT_EQ(r->sha256.size(), 64u);
  for (char c : r->sha256)
    EXPECT_TRUE(std::isxdigit(static_cast<unsigned char>(c)) && !std::isupper(static_cast<unsigned char>(c)))
        << r->sha256;
  EXPECT_EQ(r->sha256, Sha256::ofFile(r->file));
  EXPECT_EQ(k.plugins().find("nope"), nullptr);

  // Its types are registered under its name, and its code runs.
  const TypeInfo* t = k.registry().find(Kind::Shape, "FixtureShape");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->plugin, "fixture-good");
  Diagnostics diag;
  Expression expr;
  ComponentFactory f(k.registry(), diag, expr);
  auto shape =
      std::dynamic_pointer_cast<Shape>(f.build(Kind::Shape, json{{"type", "FixtureShape"}, {"size", 2}}, "/s"));
  ASSERT_NE(shape, nullptr) << fakes::listProblems(diag.problems());
  EXPECT_EQ(shape->volume(), 8.0);
  EXPECT_EQ(shape->massProperties(10).mass, 80.0);
  // Registration is back to the kernel's own name afterwards.
  fakes::component<fakes::FakeBall>(k.registry(), Kind::Shape, "AfterThePlugin", "a shape");
  EXPECT_EQ(fakes::deref(k.registry().find("AfterThePlugin")).plugin, "core");
}

TEST(PluginLoader, ProvenanceListsThePlugin) {
  Kernel k;
  k.loadPlugins({fixtureDir("good")});
  Simulation sim;
  const json p = k.provenance(sim);
  ASSERT_EQ(p["plugins"].size(), 1u);
  EXPECT_EQ(p["plugins"][0]["name"], "fixture-good");
  EXPECT_EQ(p["plugins"][0]["version"], "1.2.3");
  EXPECT_EQ(p["plugins"][0]["sha256"], k.plugins().loaded()[0].sha256);
  EXPECT_EQ(p["plugins"][0]["abi"], kernelAbi());
  EXPECT_EQ(p["kernel"]["abi"], kernelAbi());
}

TEST(PluginLoader, MajorAbiMismatchIsRefused) {
  Kernel k;
  const fs::path file = fixtureDir("abi-major") / "libsudodem_fixture-abimajor.so";
  const InputError e = loadError(k, {fixtureDir("abi-major")});
  ASSERT_EQ(e.problems().size(), 1u);
  const Problem& p = e.problems()[0];
  EXPECT_EQ(fs::path(p.file), file);
  EXPECT_TRUE(contains(e.what(), file.string())) << e.what();
  EXPECT_TRUE(contains(p.message, "plugin ABI 99.0")) << p.message;
  EXPECT_TRUE(contains(p.message, "plugin ABI " + kernelAbi())) << p.message;
  EXPECT_TRUE(contains(p.message, "rebuild")) << p.message;
  // Refused before its register function ran.
  EXPECT_EQ(k.registry().find("FixtureShape"), nullptr);
  EXPECT_TRUE(k.plugins().loaded().empty());
}

TEST(PluginLoader, NewerMinorAbiIsRefused) {
  Kernel k;
  const InputError e = loadError(k, {fixtureDir("abi-minor")});
  ASSERT_EQ(e.problems().size(), 1u);
  const Problem& p = e.problems()[0];
  EXPECT_EQ(fs::path(p.file), fixtureDir("abi-minor") / "libsudodem_fixture-abiminor.so");
  EXPECT_TRUE(contains(p.message, std::to_string(kernelAbiMajor()) + ".99")) << p.message;
  EXPECT_TRUE(contains(p.message, kernelAbi())) << p.message;
  EXPECT_TRUE(contains(p.message, "upgrade")) << p.message;
  EXPECT_EQ(k.registry().find("FixtureShape"), nullptr);
  EXPECT_TRUE(k.plugins().loaded().empty());
}

TEST(PluginLoader, ForeignBuildKeyIsRefusedNamingTheDifferingFields) {
  Kernel k;
  const InputError e = loadError(k, {fixtureDir("build-key")});
  ASSERT_EQ(e.problems().size(), 1u);
  const Problem& p = e.problems()[0];
  EXPECT_EQ(fs::path(p.file), fixtureDir("build-key") / "libsudodem_fixture-buildkey.so");
  const auto kernelFields = buildKeyFields(kernelBuildKey());
  ASSERT_TRUE(kernelFields.count("compiler"));
  EXPECT_TRUE(contains(p.message, "compiler: plugin gcc-1, kernel " + kernelFields.at("compiler"))) << p.message;
  EXPECT_TRUE(contains(p.message, "eigen: plugin 0.0.0, kernel " + kernelFields.at("eigen"))) << p.message;
  // Fields that agree are not blamed.
  EXPECT_FALSE(contains(p.message, "real:")) << p.message;
  EXPECT_FALSE(contains(p.message, "cxx11abi:")) << p.message;
  EXPECT_TRUE(contains(p.message, "fixture-buildkey")) << p.message;
  EXPECT_TRUE(contains(p.message, "rebuild")) << p.message;
  EXPECT_EQ(k.registry().find("FixtureShape"), nullptr);
  EXPECT_TRUE(k.plugins().loaded().empty());
}

TEST(PluginLoader, LibraryWithoutManifestIsRefused) {
  Kernel k;
  const InputError e = loadError(k, {fixtureDir("no-manifest")});
  ASSERT_EQ(e.problems().size(), 1u);
  const Problem& p = e.problems()[0];
  EXPECT_EQ(fs::path(p.file), fixtureDir("no-manifest") / "libsudodem_nomanifest.so");
  EXPECT_TRUE(contains(p.message, "no manifest")) << p.message;
  EXPECT_TRUE(contains(p.message, "SUDODEM_PLUGIN")) << p.message;
}

TEST(PluginLoader, FileThatIsNotALibraryIsRefused) {
  const auto dir = test::freshTempDir("unit-notalib");
  {
    std::ofstream out(dir / "libsudodem_text.so");
    out << "this is not an ELF file\n";
  }
  Kernel k;
  const InputError e = loadError(k, {dir});
  ASSERT_EQ(e.problems().size(), 1u);
  EXPECT_EQ(fs::path(e.problems()[0].file), dir / "libsudodem_text.so");
  EXPECT_TRUE(contains(e.problems()[0].message, "not a loadable shared library")) << e.problems()[0].message;
  fs::remove_all(dir);
}

TEST(PluginLoader, OnlyLibsudodemSharedObjectsAreConsidered) {
  const auto dir = test::freshTempDir("unit-otherfiles");
  for (const char* name : {"README.md", "libother.so", "libsudodem_x.so.txt", "sudodem_y.so"}) {
    std::ofstream out(dir / name);
    out << "not a plugin\n";
  }
  Kernel k;
  EXPECT_NO_THROW(k.loadPlugins({dir}));
  EXPECT_TRUE(k.plugins().loaded().empty());
  fs::remove_all(dir);
}

TEST(PluginLoader, MissingDirectoryIsSkipped) {
  Kernel k;
  EXPECT_NO_THROW(k.loadPlugins({fixtureDir("does-not-exist"), fixtureDir("good")}));
  EXPECT_EQ(k.plugins().loaded().size(), 1u);
}

TEST(PluginLoader, DuplicateTypeNameNamesBothPlugins) {
  Kernel k;
  const InputError e = loadError(k, {fixtureDir("duplicate")});
  ASSERT_EQ(e.problems().size(), 1u);
  const Problem& p = e.problems()[0];
  // Files load in sorted order: dup-a registers FixtureShape first, dup-b clashes.
  EXPECT_EQ(fs::path(p.file), fixtureDir("duplicate") / "libsudodem_fixture-dup-b.so");
  EXPECT_TRUE(contains(p.message, "'FixtureShape'")) << p.message;
  EXPECT_TRUE(contains(p.message, "'fixture-dup-a'")) << p.message;
  EXPECT_TRUE(contains(p.message, "'fixture-dup-b'")) << p.message;
  ASSERT_NE(k.registry().find("FixtureShape"), nullptr);
  EXPECT_EQ(fakes::deref(k.registry().find("FixtureShape")).plugin, "fixture-dup-a");
  EXPECT_NE(k.plugins().find("fixture-dup-a"), nullptr);
  EXPECT_EQ(k.plugins().find("fixture-dup-b"), nullptr);
}

TEST(PluginLoader, ARefusedPluginLeavesNothingInTheRegistry) {
  // dup-b registers "FixtureExtra-fixture-dup-b" before its clash on "FixtureShape": that
  // registration must be rolled back with the rest of the refused plugin.
  Kernel k;
  loadError(k, {fixtureDir("duplicate")});
  EXPECT_NE(k.registry().find("FixtureExtra-fixture-dup-a"), nullptr);
  EXPECT_EQ(k.registry().find("FixtureExtra-fixture-dup-b"), nullptr)
      << "the refused plugin's earlier registrations must be rolled back";
  // Destroying the kernel afterwards must be safe (this test crashed when the refused
  // library was unloaded while factories of it were still registered).
}

TEST(PluginLoader, TheFirstPluginOfANameWins) {
  {
    Kernel k;
    EXPECT_NO_THROW(k.loadPlugins({fixtureDir("good"), fixtureDir("shadow")}));
    ASSERT_EQ(k.plugins().loaded().size(), 1u);
    const PluginRecord* r = k.plugins().find("fixture-good");
    ASSERT_NE(r, nullptr);
    EXPECT_EQ(r->version, "1.2.3");
    EXPECT_EQ(fs::canonical(r->file).parent_path(), fs::canonical(fixtureDir("good")));
    EXPECT_EQ(fakes::deref(k.registry().find("FixtureShape")).plugin, "fixture-good");
  }
  {
    Kernel k;
    EXPECT_NO_THROW(k.loadPlugins({fixtureDir("shadow"), fixtureDir("good")}));
    ASSERT_EQ(k.plugins().loaded().size(), 1u);
    const PluginRecord* r = k.plugins().find("fixture-good");
    ASSERT_NE(r, nullptr);
    EXPECT_EQ(r->version, "9.9.9");
    EXPECT_EQ(fs::canonical(r->file).parent_path(), fs::canonical(fixtureDir("shadow")));
  }
}

TEST(PluginLoader, OnlyRestrictsByPluginFileName) {
  Kernel k;
  k.loadPlugins({fixtureDir("good"), fixtureDir("duplicate")}, {"fixture-dup-a"});
  ASSERT_EQ(k.plugins().loaded().size(), 1u);
  EXPECT_NE(k.plugins().find("fixture-dup-a"), nullptr);
  EXPECT_EQ(fakes::deref(k.registry().find("FixtureShape")).plugin, "fixture-dup-a");
}

TEST(PluginLoader, LoadFileDirectly) {
  Kernel k;
  PluginLoader loader;
  loader.loadFile(fixtureDir("good") / "libsudodem_fixture-good.so", k.registry());
  ASSERT_EQ(loader.loaded().size(), 1u);
  EXPECT_NE(k.registry().find("FixtureShape"), nullptr);
  // The same plugin again is shadowed, not an error.
  EXPECT_NO_THROW(loader.loadFile(fixtureDir("shadow") / "libsudodem_fixture-good.so", k.registry()));
  EXPECT_EQ(loader.loaded().size(), 1u);
}

TEST(PluginLoader, SearchPathReadsTheEnvironmentAfterTheExplicitDirectories) {
  const char* old = std::getenv("SUDODEM_PLUGIN_PATH");
  const std::string saved = old != nullptr ? old : "";
  ::setenv("SUDODEM_PLUGIN_PATH", "/env/a::/env/b", 1);
  const auto dirs = Kernel::pluginSearchPath({"/explicit"});
  if (old != nullptr)
    ::setenv("SUDODEM_PLUGIN_PATH", saved.c_str(), 1);
  else
    ::unsetenv("SUDODEM_PLUGIN_PATH");
  ASSERT_EQ(dirs.size(), 4u);
  EXPECT_EQ(dirs[0], "/explicit");
  EXPECT_EQ(dirs[1], "/env/a");
  EXPECT_EQ(dirs[2], "/env/b");
  EXPECT_EQ(dirs[3].filename(), "plugins");
  EXPECT_EQ(dirs[3].parent_path().filename(), "sudodem");
}

TEST(PluginLoader, SearchPathPutsExplicitDirectoriesFirst) {
  const auto dirs = Kernel::pluginSearchPath({"/first", "/second"});
  ASSERT_GE(dirs.size(), 2u);
  EXPECT_EQ(dirs[0], "/first");
  EXPECT_EQ(dirs[1], "/second");
  EXPECT_EQ(dirs.back().filename(), "plugins");
}

}  // namespace
}  // namespace sudodem

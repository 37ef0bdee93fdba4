// SPDX-License-Identifier: GPL-3.0-or-later
// The VTK writer's byte layout (read back with zlib here; python3-meshio reads the files in
// tests/vtk) and the recorder's series across a resume.
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "VTKRecorder.hpp"
#include "VtuFile.hpp"
#include "sudodem/PlaneShape.hpp"
#include "sudodem/Registrar.hpp"
#include "sudodem/SphereShape.hpp"

using namespace sudodem;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::uint64_t u64(const std::string& s, std::size_t at) {
  std::uint64_t v = 0;
  std::memcpy(&v, s.data() + at, 8);
  return v;
}

/// The uncompressed bytes of the appended array at `offset` (VTK's zlib block layout).
std::string arrayAt(const std::string& file, std::size_t offset) {
  const std::size_t data = file.find('_', file.find("<AppendedData")) + 1;
  std::size_t at = data + offset;
  const std::uint64_t blocks = u64(file, at);
  std::size_t c = at + 24 + 8 * blocks;
  std::string out;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t csize = u64(file, at + 24 + 8 * b);
    std::string buf(u64(file, at + 8), '\0');
    uLongf n = buf.size();
    EXPECT_EQ(
        uncompress(reinterpret_cast<Bytef*>(buf.data()), &n, reinterpret_cast<const Bytef*>(file.data() + c), csize),
        Z_OK);
    out.append(buf.data(), n);
    c += csize;
  }
  return out;
}

std::size_t offsetOf(const std::string& file, const std::string& name) {
  const std::size_t tag = file.find("Name=\"" + name + "\"");
  EXPECT_NE(tag, std::string::npos) << name;
  const std::size_t o = file.find("offset=\"", tag) + 8;
  return std::stoull(file.substr(o, file.find('"', o) - o));
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("sudodem-vtk-test-" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

void addSphere(Scene& s, Real r, const Vector3r& pos) {
  auto sp = std::make_shared<SphereShape>();
  sp->radius = r;
  s.bodies.add(sp, 0, pos);
}

}  // namespace

TEST(VtuFile, ArraysReadBackThroughTheZlibBlocks) {
  VtuFile f(1, false);
  f.setPoints({Vector3r(1, 2, 3), Vector3r(4, 5, 6)});
  f.pointData("id", std::vector<std::int32_t>{7, 9});
  f.pointData("v", std::vector<Real>{0.5, -1.25, 2, 3, 4, 5}, 3);
  f.addCells(VtuFile::Vertex, 1, {0, 1});
  const std::string s = f.str();
  EXPECT_NE(s.find("NumberOfPoints=\"2\" NumberOfCells=\"2\""), std::string::npos);
  const std::string id = arrayAt(s, offsetOf(s, "id"));
  ASSERT_EQ(id.size(), 8u);
  std::int32_t ids[2];
  std::memcpy(ids, id.data(), 8);
  EXPECT_EQ(ids[0], 7);
  EXPECT_EQ(ids[1], 9);
  const std::string v = arrayAt(s, offsetOf(s, "v"));
  ASSERT_EQ(v.size(), 24u);
  float fv[6];
  std::memcpy(fv, v.data(), 24);
  EXPECT_EQ(fv[1], -1.25f);
  const std::string types = arrayAt(s, offsetOf(s, "types"));
  EXPECT_EQ(types, std::string("\x01\x01", 2));
  EXPECT_NE(s.find("\n</AppendedData>"), std::string::npos);
}

// Steps written again after a resume replace their entries; the series never holds a step
// twice or loses one before the checkpoint.
TEST(VTKRecorder, ResumedSeriesHasNoGapOrDuplicate) {
  TempDir dir;
  Scene scene;
  scene.outputDir = dir.path;
  scene.dt = 0.1;
  addSphere(scene, 0.5, Vector3r(0, 0, 1));
  addSphere(scene, 0.5, Vector3r(0, 0, 2));
  auto wall = std::make_shared<PlaneShape>();
  wall->axis = 2;
  scene.bodies.add(wall, 0, Vector3r(0, 0, 0.5));
  scene.contacts.insert(0, 1);
  scene.contacts[0].geom = std::make_unique<IGeom>();
  scene.contacts[0].phys = std::make_unique<IPhys>();
  scene.contacts[0].phys->normalForce = Vector3r(0, 0, 3);

  auto rec = sudodem::make<VTKRecorder>(nlohmann::json{{"fileBase", "out/run"}, {"iterPeriod", 10}});
  rec->setup(scene);
  nlohmann::json saved;
  for (long long it : {0, 10, 20, 30}) {
    scene.iter = it;
    scene.time = 0.1 * static_cast<double>(it);
    rec->run(scene);
    if (it == 10) rec->saveState(saved);
  }
  const fs::path pvd = dir.path / "out" / "run-particles.pvd";
  ASSERT_TRUE(fs::exists(pvd));
  for (int k = 0; k < VTKRecorder::KindCount; ++k) EXPECT_TRUE(fs::exists(rec->stepPath(k, 30))) << k;

  auto resumed = sudodem::make<VTKRecorder>(nlohmann::json{{"fileBase", "out/run"}, {"iterPeriod", 10}});
  resumed->loadState(saved);
  resumed->setup(scene);
  for (long long it : {20, 30, 40}) {
    scene.iter = it;
    resumed->run(scene);
  }
  const std::string series = slurp(pvd);
  for (long long it : {0, 10, 20, 30, 40}) {
    char name[64];
    std::snprintf(name, sizeof name, "run-particles-%09lld.vtu", it);
    const std::string needle = std::string("file=\"") + name + "\"";
    const std::size_t at = series.find(needle);
    EXPECT_NE(at, std::string::npos) << it;
    EXPECT_EQ(series.find(needle, at + 1), std::string::npos) << it;
  }
  // The contact: one line, its normal force as stored.
  const std::string contacts = slurp(resumed->stepPath(VTKRecorder::Contacts, 40));
  EXPECT_NE(contacts.find("NumberOfPoints=\"2\" NumberOfCells=\"1\""), std::string::npos);
  const std::string fn = arrayAt(contacts, offsetOf(contacts, "normalForce"));
  float f[3];
  std::memcpy(f, fn.data(), 12);
  EXPECT_EQ(f[2], 3.0f);
  // The wall: one rectangle.
  const std::string walls = slurp(resumed->stepPath(VTKRecorder::Walls, 40));
  EXPECT_NE(walls.find("NumberOfPoints=\"4\" NumberOfCells=\"1\""), std::string::npos);
}

TEST(VTKRecorder, RefusesAnUnknownKind) {
  EXPECT_THROW(sudodem::make<VTKRecorder>(nlohmann::json{{"what", {"particles", "surface"}}}), std::exception);
}

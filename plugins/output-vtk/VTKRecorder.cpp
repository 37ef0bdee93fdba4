// SPDX-License-Identifier: GPL-3.0-or-later
#include "VTKRecorder.hpp"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "VtuFile.hpp"
#include "sudodem/ConvexShape.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/PlaneShape.hpp"
#include "sudodem/Suggest.hpp"

namespace sudodem {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kKinds = {"particles", "surfaces", "walls", "contacts"};

std::string number17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

const char* VTKRecorder::kindName(int k) { return kKinds[static_cast<std::size_t>(k)].c_str(); }

void VTKRecorder::declare(Declaration<VTKRecorder>& d) {
  d.string("fileBase", &VTKRecorder::fileBase_, "vtk/sudodem",
           "start of every file's path: <fileBase>-<kind>.pvd and <fileBase>-<kind>-<step>.vtu; a relative path "
           "resolves under the output directory (--out)");
  d.strings("what", &VTKRecorder::what_, {"particles", "surfaces", "walls", "contacts"},
            "what to write, any of: particles (points with id, material, radius, halfExtents, velocity, angVel, "
            "orientation_wxyz, force, torque, coordination), surfaces (the particles' true shapes, cell data id and "
            "material), walls (rectangles sized to the packing), contacts (lines between the bodies with "
            "normalForce, shearForce)");
  d.integer("resolution", &VTKRecorder::resolution_, SurfaceMesh::kDefaultResolution,
            "surface tessellation: each edge of an icosahedron of directions cut into this many parts (10 k^2 + 2 "
            "points per particle); a sphere's mesh is within 1 - cos of about 0.55/k rad of its radius "
            "(docs/visualisation.md)")
      .range(1, 64);
  d.integer("compressionLevel", &VTKRecorder::compression_, 1, "zlib level: 1 fastest, 9 smallest files").range(1, 9);
  d.boolean("float64", &VTKRecorder::float64_, false,
            "write reals as 64-bit floats (default 32-bit: 7 digits, half the size)");
  d.attribute("files", &VTKRecorder::files_, "VTK files written so far");
}

VTKRecorder::VTKRecorder() = default;
VTKRecorder::~VTKRecorder() = default;

void VTKRecorder::configure() {
  std::fill(std::begin(want_), std::end(want_), false);
  for (std::size_t i = 0; i < what_.size(); ++i) {
    const auto it = std::find(kKinds.begin(), kKinds.end(), what_[i]);
    if (it == kKinds.end()) {
      throw ParamError("/what/" + std::to_string(i),
                       unknownNameMessage("unknown output kind", what_[i], "", kKinds, "kinds"));
    }
    want_[it - kKinds.begin()] = true;
  }
  if (what_.empty()) throw ParamError("/what", "'what' must name at least one of particles, surfaces, walls, contacts");
  if (fileBase_.empty()) throw ParamError("/fileBase", "'fileBase' must not be empty");
}

fs::path VTKRecorder::seriesPath(int kind) const { return fs::path(base_.string() + "-" + kindName(kind) + ".pvd"); }

fs::path VTKRecorder::stepPath(int kind, long long iter) const {
  char step[32];
  std::snprintf(step, sizeof step, "%09lld", iter);
  return fs::path(base_.string() + "-" + kindName(kind) + "-" + step + ".vtu");
}

void VTKRecorder::setup(Scene& scene) {
  base_ = OutputFile::resolve(fileBase_, scene.outputDir);
  if (base_.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(base_.parent_path(), ec);
    if (ec) {
      throw std::runtime_error("VTKRecorder: cannot create the directory " + base_.parent_path().string() + ": " +
                               ec.message());
    }
  }
}

const VTKRecorder::ShapeInfo& VTKRecorder::infoOf(const std::shared_ptr<Shape>& shape) {
  auto it = shapes_.find(shape);
  if (it != shapes_.end()) return it->second;
  ShapeInfo info;
  if (const auto* c = dynamic_cast<const ConvexShape*>(shape.get())) {
    if (want_[Surfaces]) info.mesh = c->surfaceMesh(resolution_);
    for (int k = 0; k < 3; ++k) {
      const Vector3r e = Vector3r::Unit(k);
      info.halfExtents[k] = (c->supportValue(e) + c->supportValue(-e)) / 2;
    }
  } else {
    info.halfExtents = Vector3r::Constant(shape->boundingRadius());
  }
  return shapes_.emplace(shape, std::move(info)).first->second;
}

std::string VTKRecorder::particles(const Scene& s) {
  const BodyStore& b = s.bodies;
  std::vector<std::int32_t> coordination(b.size(), 0);
  for (const auto& c : s.contacts) {
    if (!c.isReal()) continue;
    ++coordination[static_cast<std::size_t>(c.id1)];
    ++coordination[static_cast<std::size_t>(c.id2)];
  }
  std::vector<Vector3r> pts;
  std::vector<std::int32_t> id, material, coord, cells;
  std::vector<Real> radius, half, vel, angVel, ori, force, torque;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (PlaneShape::is(*b.shape[i])) continue;
    cells.push_back(static_cast<std::int32_t>(pts.size()));
    pts.push_back(b.pos[i]);
    id.push_back(static_cast<std::int32_t>(i));
    material.push_back(b.material[i]);
    coord.push_back(coordination[i]);
    radius.push_back(b.shape[i]->boundingRadius());
    const Vector3r& h = infoOf(b.shape[i]).halfExtents;
    half.insert(half.end(), {h.x(), h.y(), h.z()});
    const std::pair<std::vector<Real>*, const Vector3r*> vectors[] = {
        {&vel, &b.vel[i]}, {&angVel, &b.angVel[i]}, {&force, &b.force[i]}, {&torque, &b.torque[i]}};
    for (const auto& [to, v] : vectors) to->insert(to->end(), {v->x(), v->y(), v->z()});
    const Quaternionr& q = b.ori[i];
    ori.insert(ori.end(), {q.w(), q.x(), q.y(), q.z()});
  }
  VtuFile f(compression_, float64_);
  f.pointData("id", id);
  f.pointData("material", material);
  f.pointData("radius", radius);
  f.pointData("halfExtents", half, 3);
  f.pointData("velocity", vel, 3);
  f.pointData("angVel", angVel, 3);
  f.pointData("orientation_wxyz", ori, 4);
  f.pointData("force", force, 3);
  f.pointData("torque", torque, 3);
  f.pointData("coordination", coord);
  f.setPoints(pts);
  f.addCells(VtuFile::Vertex, 1, cells);
  return f.str();
}

std::string VTKRecorder::surfaces(const Scene& s) {
  const BodyStore& b = s.bodies;
  SurfaceCells& c = surfaceCells_;
  if (c.shapes != b.shape || c.materials != b.material) {
    std::vector<std::int32_t> tri, offsets, id, material;
    std::int32_t first = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      const SurfaceMesh& m = infoOf(b.shape[i]).mesh;
      for (const auto& t : m.triangles) {
        tri.insert(tri.end(), {first + t[0], first + t[1], first + t[2]});
        offsets.push_back(static_cast<std::int32_t>(tri.size()));
      }
      first += static_cast<std::int32_t>(m.vertices.size());
      id.insert(id.end(), m.triangles.size(), static_cast<std::int32_t>(i));
      material.insert(material.end(), m.triangles.size(), b.material[i]);
    }
    c.count = offsets.size();
    c.cells = VtuFile::compressCells(tri, offsets, std::vector<std::uint8_t>(c.count, VtuFile::Triangle), compression_);
    c.id = VtuFile::compress(id.data(), id.size() * sizeof(std::int32_t), compression_);
    c.material = VtuFile::compress(material.data(), material.size() * sizeof(std::int32_t), compression_);
    c.shapes = b.shape;
    c.materials = b.material;
  }
  std::vector<Vector3r> pts;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const SurfaceMesh& m = infoOf(b.shape[i]).mesh;
    const Matrix3r R = b.ori[i].toRotationMatrix();
    for (const auto& v : m.vertices) pts.push_back(b.pos[i] + R * v);
  }
  VtuFile f(compression_, float64_);
  f.cellDataCompressed("id", c.id);
  f.cellDataCompressed("material", c.material);
  f.setPoints(pts, pointsLevel_);
  f.setCompressedCells(c.count, c.cells);
  return f.str();
}

std::string VTKRecorder::walls(const Scene& s) {
  const BodyStore& b = s.bodies;
  // The packing's box: the particles' bounding spheres, stretched to reach every wall's
  // plane along its normal, so that the rectangles of a box of walls meet at its edges.
  Vector3r lo = Vector3r::Constant(std::numeric_limits<Real>::infinity()), hi = -lo;
  bool any = false;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (PlaneShape::is(*b.shape[i])) continue;
    const Real r = b.shape[i]->boundingRadius();
    if (!std::isfinite(r)) continue;
    lo = lo.cwiseMin(b.pos[i] - Vector3r::Constant(r));
    hi = hi.cwiseMax(b.pos[i] + Vector3r::Constant(r));
    any = true;
  }
  for (std::size_t i = 0; i < b.size(); ++i) {
    const auto* w = dynamic_cast<const PlaneShape*>(b.shape[i].get());
    if (w == nullptr) continue;
    if (!any) lo = hi = b.pos[i], any = true;
    lo[w->axis] = std::min(lo[w->axis], b.pos[i][w->axis]);
    hi[w->axis] = std::max(hi[w->axis], b.pos[i][w->axis]);
  }
  const Real size = any ? (hi - lo).maxCoeff() : 0;
  const Real pad = size > 0 ? 0 : 1;  // a lone wall still shows
  std::vector<Vector3r> pts;
  std::vector<std::int32_t> quads, id;
  std::vector<Real> normal;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const auto* w = dynamic_cast<const PlaneShape*>(b.shape[i].get());
    if (w == nullptr) continue;
    const int a = w->axis, u = (a + 1) % 3, v = (a + 2) % 3;
    const auto first = static_cast<std::int32_t>(pts.size());
    // Counter-clockwise seen from +axis: u, v, axis is a right-handed frame.
    for (const auto& [cu, cv] : {std::pair{lo[u] - pad, lo[v] - pad}, std::pair{hi[u] + pad, lo[v] - pad},
                                 std::pair{hi[u] + pad, hi[v] + pad}, std::pair{lo[u] - pad, hi[v] + pad}}) {
      Vector3r p;
      p[a] = b.pos[i][a];
      p[u] = cu;
      p[v] = cv;
      pts.push_back(p);
    }
    quads.insert(quads.end(), {first, first + 1, first + 2, first + 3});
    id.push_back(static_cast<std::int32_t>(i));
    Vector3r n = Vector3r::Zero();
    n[a] = w->sense < 0 ? -1 : 1;
    normal.insert(normal.end(), {n.x(), n.y(), n.z()});
  }
  VtuFile f(compression_, float64_);
  f.cellData("id", id);
  f.cellData("normal", normal, 3);
  f.setPoints(pts);
  f.addCells(VtuFile::Quad, 4, quads);
  return f.str();
}

std::string VTKRecorder::contacts(const Scene& s) {
  const BodyStore& b = s.bodies;
  std::vector<Vector3r> pts;
  std::vector<std::int32_t> lines, id1, id2;
  std::vector<Real> fn, fs, fnMag, depth;
  for (const auto& c : s.contacts) {
    if (!c.isReal()) continue;
    const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
    const auto first = static_cast<std::int32_t>(pts.size());
    // A wall's position is any point of its plane: its end of the line is the contact point.
    pts.push_back(PlaneShape::is(*b.shape[i1]) ? c.geom->contactPoint : b.pos[i1]);
    pts.push_back(PlaneShape::is(*b.shape[i2]) ? c.geom->contactPoint : b.pos[i2]);
    lines.insert(lines.end(), {first, first + 1});
    id1.push_back(c.id1);
    id2.push_back(c.id2);
    const Vector3r& n = c.phys->normalForce;
    const Vector3r& t = c.phys->shearForce;
    fn.insert(fn.end(), {n.x(), n.y(), n.z()});
    fs.insert(fs.end(), {t.x(), t.y(), t.z()});
    fnMag.push_back(n.norm());
    depth.push_back(c.geom->penetrationDepth);
  }
  VtuFile f(compression_, float64_);
  f.cellData("id1", id1);
  f.cellData("id2", id2);
  f.cellData("normalForce", fn, 3);
  f.cellData("shearForce", fs, 3);
  f.cellData("normalForceMagnitude", fnMag);
  f.cellData("penetrationDepth", depth);
  f.setPoints(pts);
  f.addCells(VtuFile::Line, 2, lines);
  return f.str();
}

void VTKRecorder::run(Scene& scene) {
  if (base_.empty()) throw std::logic_error("VTKRecorder::run() called before setup()");
  // A step written again (a resumed run repeats the steps after its checkpoint) replaces
  // its entry; later entries belong to a run that no longer exists.
  while (!entries_.empty() && entries_.back().iter >= scene.iter) entries_.pop_back();
  for (int k = 0; k < KindCount; ++k) {
    if (!want_[k]) continue;
    const std::string content = k == Particles  ? particles(scene)
                                : k == Surfaces ? surfaces(scene)
                                : k == Walls    ? walls(scene)
                                                : contacts(scene);
    // Unsynced: a flush per file would cost more than writing it (docs/visualisation.md).
    out_.replace(stepPath(k, scene.iter), content, false);
    ++files_;
  }
  entries_.push_back({scene.iter, scene.time});
  for (int k = 0; k < KindCount; ++k) {
    if (want_[k]) writeSeries(k);
  }
  // Shapes of removed bodies are held only by the cache.
  for (auto it = shapes_.begin(); it != shapes_.end();) {
    it = it->first.use_count() == 1 ? shapes_.erase(it) : std::next(it);
  }
}

void VTKRecorder::writeSeries(int kind) const {
  std::string x =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "<Collection>\n";
  for (const auto& e : entries_) {
    x += "<DataSet timestep=\"" + number17(e.time) + "\" group=\"\" part=\"0\" file=\"" +
         stepPath(kind, e.iter).filename().string() + "\"/>\n";
  }
  x += "</Collection>\n</VTKFile>\n";
  out_.replace(seriesPath(kind), x, false);
}

void VTKRecorder::saveState(nlohmann::json& out) const {
  PeriodicEngine::saveState(out);
  nlohmann::json e = nlohmann::json::array();
  for (const auto& x : entries_) e.push_back({x.iter, x.time});
  out["entries"] = e;
  out["files"] = files_;
}

void VTKRecorder::loadState(const nlohmann::json& in) {
  PeriodicEngine::loadState(in);
  entries_.clear();
  for (const auto& x : in.at("entries")) entries_.push_back({x.at(0).get<long long>(), x.at(1).get<double>()});
  files_ = in.at("files").get<long long>();
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "RenderState.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "sudodem/ConvexShape.hpp"
#include "sudodem/PlaneShape.hpp"
#include "sudodem/SphereShape.hpp"
#include "sudodem/kernel/Diagnostics.hpp"

#include "VtuReader.hpp"

namespace sudodem {

namespace {

double param(const nlohmann::json& p, const char* key, double fallback) {
  return p.contains(key) && p[key].is_number() ? p[key].get<double>() : fallback;
}

}  // namespace

RenderState RenderState::fromScene(const Scene& scene, int resolution) {
  RenderState st;
  for (const auto& m : scene.materials) st.materialLabels.push_back(m->label.empty() ? m->typeName : m->label);
  const BodyStore& b = scene.bodies;
  // Bodies made from one template share their shape's parameters: one mesh for all of them.
  std::unordered_map<std::string, std::shared_ptr<const SurfaceMesh>> meshes;
  std::vector<double> coordination(b.size(), 0);
  for (const auto& c : scene.contacts) {
    if (!c.isReal()) continue;
    coordination[static_cast<std::size_t>(c.id1)] += 1;
    coordination[static_cast<std::size_t>(c.id2)] += 1;
  }
  std::vector<double> speed, spin, coord, radius;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Shape& s = *b.shape[i];
    if (const auto* w = dynamic_cast<const PlaneShape*>(&s)) {
      st.walls.push_back({static_cast<long long>(i), w->axis, w->sense, b.pos[i][w->axis]});
      continue;
    }
    Body body;
    body.id = static_cast<long long>(i);
    body.pos = b.pos[i];
    body.ori = b.ori[i];
    body.material = b.material[i];
    body.radius = s.boundingRadius();
    const nlohmann::json& p = s.parameters;
    if (const auto* sp = dynamic_cast<const SphereShape*>(&s)) {
      body.kind = Kind::Sphere;
      body.radius = sp->radius;
    } else if (s.typeName == "Superquadrics" && p.is_object() && p.contains("rx")) {
      // The one shape POV-Ray draws exactly with a primitive of its own (PovScene maps the
      // exponents); its `isSphere` variant is still a superellipsoid with eps 1.
      body.kind = Kind::Superellipsoid;
      body.semiAxes = Vector3r(param(p, "rx", 0), param(p, "ry", 0), param(p, "rz", 0));
      body.eps1 = param(p, "eps1", 1);
      body.eps2 = param(p, "eps2", 1);
    } else if (const auto* c = dynamic_cast<const ConvexShape*>(&s)) {
      body.kind = Kind::Mesh;
      const std::string key = s.typeName + p.dump();
      auto it = meshes.find(key);
      if (it == meshes.end()) {
        it = meshes.emplace(key, std::make_shared<const SurfaceMesh>(c->surfaceMesh(resolution))).first;
      }
      body.mesh = it->second;
    } else {
      // A shape that is neither convex nor a wall: its bounding sphere at least shows where it is.
      body.kind = Kind::Sphere;
      if (!std::isfinite(body.radius)) continue;
    }
    st.bodies.push_back(std::move(body));
    speed.push_back(b.vel[i].norm());
    spin.push_back(b.angVel[i].norm());
    coord.push_back(coordination[i]);
    radius.push_back(s.boundingRadius());
  }
  st.fields["velocity"] = std::move(speed);
  st.fields["angVel"] = std::move(spin);
  st.fields["coordination"] = std::move(coord);
  st.fields["radius"] = std::move(radius);
  return st;
}

void RenderState::applyDump(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "", "cannot read the file");
  std::unordered_map<long long, std::size_t> index;
  for (std::size_t k = 0; k < bodies.size(); ++k) index[bodies[k].id] = k;
  std::unordered_map<long long, std::size_t> wallIndex;
  for (std::size_t k = 0; k < walls.size(); ++k) wallIndex[walls[k].id] = k;
  std::vector<double> speed(bodies.size(), 0), spin(bodies.size(), 0);
  std::vector<char> seen(bodies.size(), 0);
  std::string line;
  long long lineNo = 0, maxId = -1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream ls(line);
    long long id = 0;
    double v[13];
    ls >> id;
    for (double& x : v) ls >> x;
    if (!ls) {
      throw InputError(file, "",
                       "line " + std::to_string(lineNo) +
                           ": not a --dump-final line (id, then 13 numbers: pos, vel, ori w x y z, angVel)");
    }
    maxId = std::max(maxId, id);
    if (auto w = wallIndex.find(id); w != wallIndex.end()) {
      Wall& wall = walls[w->second];
      wall.position = v[wall.axis];
      continue;
    }
    auto it = index.find(id);
    if (it == index.end()) {
      throw InputError(file, "",
                       "line " + std::to_string(lineNo) + ": body " + std::to_string(id) +
                           " is not in the scene (bodies inserted while the run went on are not in it: render a "
                           "checkpoint of the run instead, --checkpoint-final)");
    }
    Body& b = bodies[it->second];
    b.pos = Vector3r(v[0], v[1], v[2]);
    b.ori = Quaternionr(v[6], v[7], v[8], v[9]).normalized();
    speed[it->second] = Vector3r(v[3], v[4], v[5]).norm();
    spin[it->second] = Vector3r(v[10], v[11], v[12]).norm();
    seen[it->second] = 1;
  }
  if (maxId < 0) throw InputError(file, "", "holds no body (an empty --dump-final file?)");
  // Bodies deleted during the run (DeleteOutsideWalls) are not in the dump.
  std::vector<Body> kept;
  std::vector<double> keptSpeed, keptSpin;
  std::map<std::string, std::vector<double>> keptFields;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    if (!seen[k]) continue;
    kept.push_back(bodies[k]);
    keptSpeed.push_back(speed[k]);
    keptSpin.push_back(spin[k]);
    for (const auto& [name, values] : fields) keptFields[name].push_back(values[k]);
  }
  bodies = std::move(kept);
  fields = std::move(keptFields);
  fields["velocity"] = std::move(keptSpeed);
  fields["angVel"] = std::move(keptSpin);
  // A dump knows no contacts.
  fields.erase("coordination");
}

RenderState RenderState::fromVtk(const std::string& file) {
  namespace fs = std::filesystem;
  const std::string name = fs::path(file).filename().string();
  std::string base, step, kind;
  for (const char* k : {"surfaces", "particles", "walls", "contacts"}) {
    const std::string mid = std::string("-") + k + "-";
    if (const auto at = name.rfind(mid); at != std::string::npos) {
      base = name.substr(0, at);
      step = name.substr(at + mid.size());
      kind = k;
      break;
    }
  }
  if (kind.empty()) {
    throw InputError(file, "",
                     "not a step of the output-vtk plugin: its name is <base>-surfaces-<step>.vtu (or -particles-, "
                     "-walls-)");
  }
  const fs::path dir = fs::path(file).parent_path();
  auto sibling = [&](const std::string& k) { return (dir / (base + "-" + k + "-" + step)).string(); };
  const std::string surfacesFile = sibling("surfaces");
  if (!fs::exists(surfacesFile)) {
    throw InputError(file, "",
                     "the step has no surfaces file " + surfacesFile +
                         " (the VTKRecorder's 'what' must include surfaces to draw the particles' shapes)");
  }
  const VtuReader surf = VtuReader::read(surfacesFile);
  const auto idIt = surf.cellData.find("id");
  if (idIt == surf.cellData.end() || idIt->second.values.size() != surf.offsets.size()) {
    throw InputError(surfacesFile, "", "not a surfaces file of output-vtk: no cell array 'id' (one per triangle)");
  }
  const auto matIt = surf.cellData.find("material");
  RenderState st;
  std::map<long long, std::size_t> index;
  // Each body's triangles, with the points they use renumbered from 0.
  std::vector<std::map<std::int64_t, int>> localIndex;
  std::vector<SurfaceMesh> meshes;
  std::int64_t start = 0;
  for (std::size_t c = 0; c < surf.offsets.size(); ++c) {
    const std::int64_t end = surf.offsets[c];
    if (end - start != 3 || end > static_cast<std::int64_t>(surf.connectivity.size())) {
      throw InputError(surfacesFile, "", "cell " + std::to_string(c) + " is not a triangle");
    }
    const auto id = static_cast<long long>(idIt->second.values[c]);
    auto [it, fresh] = index.emplace(id, st.bodies.size());
    if (fresh) {
      Body b;
      b.id = id;
      b.kind = Kind::Mesh;
      b.material = matIt != surf.cellData.end() ? static_cast<int>(matIt->second.values[c]) : 0;
      st.bodies.push_back(b);
      meshes.emplace_back();
      localIndex.emplace_back();
    }
    SurfaceMesh& m = meshes[it->second];
    auto& local = localIndex[it->second];
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      const std::int64_t p = surf.connectivity[static_cast<std::size_t>(start + k)];
      auto [li, added] = local.emplace(p, static_cast<int>(m.vertices.size()));
      if (added) m.vertices.push_back(surf.points[static_cast<std::size_t>(p)]);
      tri[static_cast<std::size_t>(k)] = li->second;
    }
    m.triangles.push_back(tri);
    start = end;
  }
  for (std::size_t k = 0; k < st.bodies.size(); ++k) {
    // Unturned, at the centre of its points: the body's position colours by x, y, z.
    Vector3r c = Vector3r::Zero();
    for (const auto& v : meshes[k].vertices) c += v;
    c /= static_cast<Real>(std::max<std::size_t>(1, meshes[k].vertices.size()));
    for (auto& v : meshes[k].vertices) v -= c;
    st.bodies[k].pos = c;
    st.bodies[k].mesh = std::make_shared<const SurfaceMesh>(std::move(meshes[k]));
  }
  int maxMaterial = -1;
  for (const auto& b : st.bodies) maxMaterial = std::max(maxMaterial, b.material);
  for (int m = 0; m <= maxMaterial; ++m) st.materialLabels.push_back("material " + std::to_string(m));

  if (const std::string wallsFile = sibling("walls"); fs::exists(wallsFile)) {
    const VtuReader w = VtuReader::read(wallsFile);
    const auto wid = w.cellData.find("id");
    const auto wn = w.cellData.find("normal");
    std::int64_t from = 0;
    for (std::size_t c = 0; c < w.offsets.size() && wn != w.cellData.end() && wid != w.cellData.end(); ++c) {
      Wall wall;
      wall.id = static_cast<long long>(wid->second.values[c]);
      int axis = 0;
      for (int a = 1; a < 3; ++a) {
        if (std::abs(wn->second.values[3 * c + static_cast<std::size_t>(a)]) >
            std::abs(wn->second.values[3 * c + static_cast<std::size_t>(axis)]))
          axis = a;
      }
      wall.axis = axis;
      wall.sense = wn->second.values[3 * c + static_cast<std::size_t>(axis)] < 0 ? -1 : 1;
      wall.position = surf.points.empty() && w.points.empty()
                          ? 0
                          : w.points[static_cast<std::size_t>(w.connectivity[static_cast<std::size_t>(from)])][axis];
      st.walls.push_back(wall);
      from = w.offsets[c];
    }
  }
  if (const std::string particlesFile = sibling("particles"); fs::exists(particlesFile)) {
    const VtuReader p = VtuReader::read(particlesFile);
    const auto pid = p.pointData.find("id");
    if (pid != p.pointData.end()) {
      for (const auto& [fname, arr] : p.pointData) {
        if (fname == "id" || fname == "material" || fname == "orientation_wxyz" || fname == "halfExtents") continue;
        std::vector<double> values(st.bodies.size(), 0);
        for (std::size_t k = 0; k < pid->second.values.size(); ++k) {
          const auto it = index.find(static_cast<long long>(pid->second.values[k]));
          if (it == index.end()) continue;
          double v = 0;
          if (arr.components == 1) {
            v = arr.values[k];
          } else {
            // Vectors colour by their magnitude.
            for (int c = 0; c < arr.components; ++c) {
              const double x = arr.values[k * static_cast<std::size_t>(arr.components) + static_cast<std::size_t>(c)];
              v += x * x;
            }
            v = std::sqrt(v);
          }
          values[it->second] = v;
        }
        st.fields[fname] = std::move(values);
      }
    }
  }
  return st;
}

void RenderState::addGeometricFields() {
  std::vector<double> id, material, x, y, z;
  for (const auto& b : bodies) {
    id.push_back(static_cast<double>(b.id));
    material.push_back(b.material);
    x.push_back(b.pos.x());
    y.push_back(b.pos.y());
    z.push_back(b.pos.z());
  }
  fields["id"] = std::move(id);
  fields["material"] = std::move(material);
  fields["x"] = std::move(x);
  fields["y"] = std::move(y);
  fields["z"] = std::move(z);
}

bool RenderState::bounds(Vector3r& lo, Vector3r& hi) const {
  lo = Vector3r::Constant(std::numeric_limits<Real>::infinity());
  hi = -lo;
  for (const auto& b : bodies) {
    if (b.mesh) {
      const Matrix3r R = b.ori.toRotationMatrix();
      for (const auto& v : b.mesh->vertices) {
        const Vector3r p = b.pos + R * v;
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    } else if (b.kind == Kind::Superellipsoid) {
      // Exact half-extents of the box-bounded superellipsoid turned by R: |R| times the semi-axes
      // is an upper bound, tight enough for framing.
      const Vector3r h = b.ori.toRotationMatrix().cwiseAbs() * b.semiAxes;
      lo = lo.cwiseMin(b.pos - h);
      hi = hi.cwiseMax(b.pos + h);
    } else {
      lo = lo.cwiseMin(b.pos - Vector3r::Constant(b.radius));
      hi = hi.cwiseMax(b.pos + Vector3r::Constant(b.radius));
    }
  }
  return !bodies.empty();
}

}  // namespace sudodem

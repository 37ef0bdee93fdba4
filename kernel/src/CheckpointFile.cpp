// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/kernel/CheckpointFile.hpp"

#include <zlib.h>

#include <bit>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "sudodem/Abi.hpp"
#include "sudodem/Engine.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/Log.hpp"
#include "sudodem/Shape.hpp"
#include "sudodem/StateIO.hpp"
#include "sudodem/kernel/AtomicFile.hpp"
#include "sudodem/kernel/ComponentFactory.hpp"
#include "sudodem/kernel/Diagnostics.hpp"
#include "sudodem/kernel/Simulation.hpp"

namespace sudodem {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

/// The parameters a component was built with, with the values its members hold now (its
/// declaration reads them), so that a checkpoint restores what the run was using.
json currentParameters(const Component& c) {
  json p = c.parameters;
  if (c.declaration == nullptr) return p;
  const json saved = c.declaration->save(c);
  for (auto it = saved.begin(); it != saved.end(); ++it) p[it.key()] = it.value();
  return p;
}

// "SDCK", then CR LF SUB LF as in PNG: a file mangled by a text transfer fails the magic.
constexpr char kMagic[8] = {'S', 'D', 'C', 'K', '\r', '\n', '\x1a', '\n'};

void putU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void putU64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
std::uint64_t getLE(std::string_view b, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i)
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)])) << (8 * i);
  return v;
}

std::uint32_t crcOf(const void* data, std::size_t n) {
  uLong crc = crc32(0L, Z_NULL, 0);
  const auto* p = static_cast<const Bytef*>(data);
  // crc32 takes a uInt length: feed large buffers in chunks.
  while (n > 0) {
    const auto chunk = static_cast<uInt>(std::min<std::size_t>(n, 1u << 30));
    crc = crc32(crc, p, chunk);
    p += chunk;
    n -= chunk;
  }
  return static_cast<std::uint32_t>(crc);
}

template <class T>
json packVector(const std::vector<T>& v) {
  return state::packReals(v);
}

}  // namespace

std::string CheckpointFile::encode(const json& payload) {
  const std::vector<std::uint8_t> cbor = json::to_cbor(payload);
  uLongf bound = compressBound(static_cast<uLong>(cbor.size()));
  std::string packed(bound, '\0');
  // Level 1: most of a checkpoint is doubles, which compress little; speed matters more.
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &bound, cbor.data(), static_cast<uLong>(cbor.size()), 1) !=
      Z_OK) {
    throw std::runtime_error("checkpoint: zlib compression failed");
  }
  packed.resize(bound);
  std::string out(kMagic, sizeof kMagic);
  putU32(out, kFormatVersion);
  putU32(out, kernelAbiMajor());
  putU32(out, kernelAbiMinor());
  putU64(out, cbor.size());
  putU64(out, packed.size());
  putU32(out, crcOf(packed.data(), packed.size()));
  out += packed;
  return out;
}

json CheckpointFile::decode(std::string_view b, const std::string& file) {
  auto fail = [&](const std::string& why) -> json { throw InputError(file, "", why); };
  if (b.size() < sizeof kMagic || std::memcmp(b.data(), kMagic, sizeof kMagic) != 0) {
    return fail("not a SudoDEM-NG checkpoint (the file does not start with the .sdck signature)");
  }
  if (b.size() < kHeaderSize)
    return fail("the checkpoint is truncated (" + std::to_string(b.size()) + " bytes, shorter than its header)");
  const auto version = static_cast<std::uint32_t>(getLE(b, 8, 4));
  const auto abiMajor = static_cast<std::uint32_t>(getLE(b, 12, 4));
  const auto abiMinor = static_cast<std::uint32_t>(getLE(b, 16, 4));
  const std::uint64_t rawSize = getLE(b, 20, 8);
  const std::uint64_t packedSize = getLE(b, 28, 8);
  const auto crc = static_cast<std::uint32_t>(getLE(b, 36, 4));
  if (version != kFormatVersion) {
    return fail("checkpoint format version " + std::to_string(version) + "; this program reads version " +
                std::to_string(kFormatVersion) + " (write the checkpoint again with a matching SudoDEM-NG)");
  }
  if (abiMajor != kernelAbiMajor()) {
    return fail("the checkpoint was written by a kernel with plugin ABI " + std::to_string(abiMajor) + "." +
                std::to_string(abiMinor) + "; this kernel has ABI " + std::to_string(kernelAbiMajor()) + "." +
                std::to_string(kernelAbiMinor()) + " (state layouts may differ)");
  }
  const std::uint64_t have = b.size() - kHeaderSize;
  if (have < packedSize) {
    return fail("the checkpoint is truncated: " + std::to_string(have) + " of " + std::to_string(packedSize) +
                " bytes of data are present");
  }
  if (have > packedSize)
    return fail("the checkpoint has " + std::to_string(have - packedSize) + " unexpected bytes after its data");
  if (crcOf(b.data() + kHeaderSize, packedSize) != crc) {
    return fail("the checkpoint is damaged (its CRC-32 does not match the data)");
  }
  if (rawSize > (std::uint64_t{1} << 40)) return fail("the checkpoint is damaged (implausible size)");
  std::vector<std::uint8_t> cbor(rawSize);
  auto outLen = static_cast<uLongf>(rawSize);
  const int rc = uncompress(cbor.data(), &outLen, reinterpret_cast<const Bytef*>(b.data() + kHeaderSize),
                            static_cast<uLong>(packedSize));
  if (rc != Z_OK || outLen != rawSize) return fail("the checkpoint is damaged (its compressed data do not decode)");
  try {
    json j = json::from_cbor(cbor);
    if (!j.is_object() || !j.contains("scene") || !j.contains("bodies"))
      return fail("the checkpoint is damaged (no scene or bodies)");
    return j;
  } catch (const json::exception& e) {
    return fail(std::string("the checkpoint is damaged (") + e.what() + ")");
  }
}

void CheckpointFile::write(const fs::path& file, const Simulation& sim) {
  if (file.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::string bytes = encode(capture(sim));
  writeFileAtomically(file, bytes);
  const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f", ms);
  log::info("checkpoint " + file.string() + ": " + std::to_string(bytes.size()) + " bytes in " + buf + " ms (step " +
            std::to_string(sim.scene.iter) + ")");
}

json CheckpointFile::read(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(file.string(), "", "no such checkpoint file");
  if (fs::is_directory(file, ec)) throw InputError(file.string(), "", "is a directory, not a checkpoint file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "", "cannot read the checkpoint file (permission denied?)");
  std::stringstream ss;
  ss << in.rdbuf();
  return decode(ss.str(), file.string());
}

json CheckpointFile::capture(const Simulation& sim) {
  const Scene& s = sim.scene;
  json j;
  j["info"] = sim.checkpointInfo;
  j["scene"] = sim.resolved;
  j["sceneFile"] = s.sceneFile.string();
  j["outputDir"] = s.outputDir.string();
  j["header"] = {{"dt", s.dt},
                 {"time", s.time},
                 {"iter", s.iter},
                 {"seed", s.seed},
                 {"dimension", s.dimension},
                 {"events", s.events},
                 {"bodiesVersion", s.bodiesVersion}};
  j["progress"] = {{"stage", sim.position.stage},
                   {"stageStarted", sim.position.stageStarted},
                   {"actionsDone", sim.position.actionsDone},
                   {"stageSteps", sim.position.stageSteps},
                   {"runSteps", sim.position.runSteps}};

  json mats = json::array();
  for (const auto& m : s.materials) mats.push_back(m ? currentParameters(*m) : json());
  j["materials"] = mats;

  // Shapes: one entry per distinct parameter set (a packing of equal spheres stores one).
  const auto& b = s.bodies;
  json shapes = json::array();
  std::map<std::string, std::size_t> seen;
  std::vector<std::int64_t> shapeIndex(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) {
    const json& p = b.shape[i]->parameters;
    const std::string key = p.dump();
    auto [it, added] = seen.try_emplace(key, shapes.size());
    if (added) shapes.push_back(p);
    shapeIndex[i] = static_cast<std::int64_t>(it->second);
  }
  json bodies;
  bodies["count"] = b.size();
  bodies["shapes"] = shapes;
  bodies["shape"] = shapeIndex;
  bodies["material"] = b.material;
  bodies["pos"] = packVector(b.pos);
  bodies["vel"] = packVector(b.vel);
  bodies["angVel"] = packVector(b.angVel);
  bodies["angMom"] = packVector(b.angMom);
  bodies["force"] = packVector(b.force);
  bodies["torque"] = packVector(b.torque);
  bodies["inertia"] = packVector(b.inertia);
  bodies["ori"] = packVector(b.ori);
  bodies["mass"] = packVector(b.mass);
  bodies["aabbMin"] = packVector(b.aabbMin);
  bodies["aabbMax"] = packVector(b.aabbMax);
  bodies["color"] = packVector(b.color);
  bodies["blockedDOFs"] = json::binary(b.blockedDOFs);
  bodies["label"] = b.label;
  j["bodies"] = bodies;

  json engines = json::array();
  for (const auto& e : s.engines) {
    json st = json::object();
    e->saveState(st);
    engines.push_back({{"parameters", currentParameters(*e)}, {"dead", e->dead}, {"state", st}});
  }
  j["engines"] = engines;

  // Contacts in container order: the force gather sums in this order.
  json contacts = json::array();
  for (const Contact& c : s.contacts) {
    json cj = {{"id1", c.id1}, {"id2", c.id2}, {"resolved", c.ig2 != nullptr}, {"iterMadeReal", c.iterMadeReal}};
    // The geometry functor's scratch decides whether it searches next step, so it is state.
    if (c.narrowPhaseHint[0] != 0 || c.narrowPhaseHint[1] != 0 || c.narrowPhaseHint[2] != 0)
      cj["hint"] = {c.narrowPhaseHint[0], c.narrowPhaseHint[1], c.narrowPhaseHint[2]};
    if (c.geom) {
      json g = json::object();
      c.geom->saveState(g);
      cj["geom"] = g;
    }
    if (c.phys) {
      json p = json::object();
      c.phys->saveState(p);
      cj["phys"] = p;
    }
    contacts.push_back(std::move(cj));
  }
  j["contacts"] = contacts;
  return j;
}

void CheckpointFile::restoreBodies(const json& ckpt, Scene& scene, ComponentFactory& factory,
                                   const std::string& pointer) {
  auto& diag = factory.diagnostics();
  const std::size_t first = scene.bodies.size();
  try {
    const json& bj = ckpt.at("bodies");
    const auto n = bj.at("count").get<std::size_t>();
    const json& shapes = bj.at("shapes");
    std::vector<std::shared_ptr<Shape>> built;
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      auto sh = std::dynamic_pointer_cast<Shape>(factory.build(Kind::Shape, shapes[k], pointer));
      if (!sh) return;  // reported (a plugin missing, say)
      built.push_back(sh);
    }
    const auto shapeIdx = bj.at("shape").get<std::vector<std::int64_t>>();
    const auto mats = bj.at("material").get<std::vector<int>>();
    const auto labels = bj.at("label").get<std::vector<std::string>>();
    if (shapeIdx.size() != n || mats.size() != n || labels.size() != n)
      throw std::runtime_error("body arrays of different lengths");
    BodyStore tmp;
    state::unpackReals(bj, "pos", tmp.pos, n);
    state::unpackReals(bj, "vel", tmp.vel, n);
    state::unpackReals(bj, "angVel", tmp.angVel, n);
    state::unpackReals(bj, "angMom", tmp.angMom, n);
    state::unpackReals(bj, "force", tmp.force, n);
    state::unpackReals(bj, "torque", tmp.torque, n);
    state::unpackReals(bj, "inertia", tmp.inertia, n);
    state::unpackReals(bj, "ori", tmp.ori, n);
    state::unpackReals(bj, "mass", tmp.mass, n);
    state::unpackReals(bj, "aabbMin", tmp.aabbMin, n);
    state::unpackReals(bj, "aabbMax", tmp.aabbMax, n);
    state::unpackReals(bj, "color", tmp.color, n);
    const auto& dofs = bj.at("blockedDOFs").get_binary();
    if (dofs.size() != n) throw std::runtime_error("blockedDOFs has the wrong length");
    auto& b = scene.bodies;
    for (std::size_t i = 0; i < n; ++i) {
      if (shapeIdx[i] < 0 || static_cast<std::size_t>(shapeIdx[i]) >= built.size())
        throw std::runtime_error("shape index out of range");
      if (mats[i] < 0 || static_cast<std::size_t>(mats[i]) >= scene.materials.size())
        throw std::runtime_error("material index out of range");
      // Bodies with the same shape parameters share one shape object (shapes are immutable).
      const auto id =
          static_cast<std::size_t>(b.add(built[static_cast<std::size_t>(shapeIdx[i])], mats[i], tmp.pos[i]));
      b.vel[id] = tmp.vel[i];
      b.angVel[id] = tmp.angVel[i];
      b.angMom[id] = tmp.angMom[i];
      b.force[id] = tmp.force[i];
      b.torque[id] = tmp.torque[i];
      b.inertia[id] = tmp.inertia[i];
      b.ori[id] = tmp.ori[i];
      b.mass[id] = tmp.mass[i];
      b.aabbMin[id] = tmp.aabbMin[i];
      b.aabbMax[id] = tmp.aabbMax[i];
      b.color[id] = tmp.color[i];
      b.blockedDOFs[id] = dofs[i];
      b.label[id] = labels[i];
    }
  } catch (const std::exception& e) {
    // No half-restored body list: drop what this call added.
    std::vector<std::uint8_t> added(scene.bodies.size(), 0);
    for (std::size_t i = first; i < added.size(); ++i) added[i] = 1;
    scene.bodies.removeIf(added);
    diag.error(pointer, std::string("the checkpoint's bodies cannot be read: ") + e.what());
  }
}

void CheckpointFile::restoreContacts(const json& ckpt, Simulation& sim, Diagnostics& diag, const std::string& pointer) {
  Scene& scene = sim.scene;
  const auto n = static_cast<BodyId>(scene.bodies.size());
  try {
    const json& list = ckpt.at("contacts");
    for (std::size_t k = 0; k < list.size(); ++k) {
      const json& cj = list[k];
      const auto id1 = cj.at("id1").get<BodyId>(), id2 = cj.at("id2").get<BodyId>();
      const std::string which =
          "contact " + std::to_string(k) + " (" + std::to_string(id1) + ", " + std::to_string(id2) + ")";
      if (id1 < 0 || id2 < 0 || id1 >= n || id2 >= n || id1 == id2)
        throw std::runtime_error(which + " names a body that does not exist");
      if (!scene.contacts.insert(id1, id2)) throw std::runtime_error(which + " is listed twice");
      // insert() appends: the new contact is the last one.
      Contact& c = scene.contacts[scene.contacts.size() - 1];
      c.id1 = id1;
      c.id2 = id2;
      c.iterMadeReal = cj.at("iterMadeReal").get<long long>();
      if (cj.contains("hint")) {
        const auto& h = cj.at("hint");
        if (!h.is_array() || h.size() != 3) throw std::runtime_error(which + ": 'hint' is not three integers");
        for (std::size_t k3 = 0; k3 < 3; ++k3) c.narrowPhaseHint[k3] = h.at(k3).get<std::int16_t>();
      }
      if (!cj.at("resolved").get<bool>()) continue;
      if (!sim.dispatcher.resolve(scene, c) || c.id1 != id1) {
        throw std::runtime_error(
            which + ": the dispatch tables of this scene have no functors for the pair in its saved order");
      }
      if (auto g = cj.find("geom"); g != cj.end()) {
        c.geom = c.ig2->newGeom();
        if (!c.geom)
          throw std::runtime_error(which + ": the geometry functor " + c.ig2->typeName +
                                   " cannot restore contacts (it has no newGeom())");
        c.geom->loadState(*g);
      }
      if (auto p = cj.find("phys"); p != cj.end()) {
        c.phys = c.ip2->newPhys();
        if (!c.phys)
          throw std::runtime_error(which + ": the physics functor " + c.ip2->typeName +
                                   " cannot restore contacts (it has no newPhys())");
        c.phys->loadState(*p);
      }
    }
  } catch (const std::exception& e) {
    scene.contacts.clear();
    diag.error(pointer, std::string("the checkpoint's contacts cannot be restored: ") + e.what());
  }
}

}  // namespace sudodem

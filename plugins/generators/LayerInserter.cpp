// SPDX-License-Identifier: GPL-3.0-or-later
#include "LayerInserter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "sudodem/Functors.hpp"
#include "sudodem/InsertionContext.hpp"
#include "sudodem/Log.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/StateIO.hpp"

namespace sudodem {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

/// Squared distance from p to the box [lo, hi] (0 inside); infinite bounds are fine.
Real boxDistance2(const Vector3r& p, const Vector3r& lo, const Vector3r& hi) {
  Real d2 = 0;
  for (int a = 0; a < 3; ++a) {
    const Real d = p[a] < lo[a] ? lo[a] - p[a] : (p[a] > hi[a] ? p[a] - hi[a] : 0);
    d2 += d * d;
  }
  return d2;
}

/// Mixes the scene's seed into a stream of the inserter's own (splitmix64's finaliser), so
/// that the inserter does not replay the generators' numbers.
std::uint64_t ownSeed(std::uint64_t sceneSeed) {
  std::uint64_t z = sceneSeed + 0x4C61796572496E73ULL;  // "LayerIns"
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

void LayerInserter::declare(Declaration<LayerInserter>& d) {
  // Depositing starts with the first step, as SudoDEM's script adds its first layer before running.
  d.setDefault("initRun", true);
  d.json("body", &LayerInserter::body_, nullptr,
         "body template, as a generator's 'body' (shape, material, ori, vel, angVel, color, ...; expressions may use n "
         "= the body's 0-based number among the inserted ones, layer = the 0-based number of the insertion, i = its "
         "0-based number within the insertion); its 'pos' is added to the drawn position (leave it out)")
      .required();
  d.integer("count", &LayerInserter::count_, 1, "bodies placed per insertion, at most").min(1).required();
  d.integer("total", &LayerInserter::total_, 1,
            "bodies to insert in all; once they are in, the engine goes dead and raises the event label.done (dep.done "
            "for the label dep; LayerInserter.done without a label)")
      .min(1)
      .required();
  d.vector3("min", &LayerInserter::min_, {0, 0, 0},
            "lower corner of the region: its horizontal extent (x, y in 3D; x in 2D) and, along the vertical axis "
            "(z in 3D, y in 2D), the floor of the slab while no body moves")
      .units("m")
      .required();
  d.vector3("max", &LayerInserter::max_, {0, 0, 0},
            "upper corner of the region; along the vertical axis the ceiling no slab goes beyond")
      .units("m")
      .required();
  d.real("height", &LayerInserter::height_, 0,
         "slab height: bodies go between the current top (the highest bounding-sphere top of the non-fixed bodies, "
         "or the floor min when there are none) and top + height, capped at the ceiling; 0: the fixed box min..max")
      .min(0)
      .units("m");
  d.real("gap", &LayerInserter::gap_, 0,
         "smallest distance between the bounding sphere of a new body and any other body's bounding sphere (or AABB, "
         "for unbounded shapes such as walls) and the region's faces")
      .min(0)
      .units("m");
  d.integer("maxAttempts", &LayerInserter::maxAttempts_, 10000,
            "candidate positions drawn per insertion, in all; an insertion that runs out places fewer bodies")
      .range(1, 1e9);
  d.integer("seed", &LayerInserter::seed_, -1,
            "seed of the engine's own random stream (positions and the template's random expressions); -1: derived "
            "from the scene's seed")
      .min(-1);
  d.attribute("inserted", &LayerInserter::inserted_, "bodies inserted so far");
  d.attribute("calls", &LayerInserter::calls_, "insertions run so far");
  d.attribute("lastPlaced", &LayerInserter::lastPlaced_, "bodies the last insertion placed");
  d.attribute("lastFloor", &LayerInserter::lastFloor_, "bottom of the last insertion's region (m)");
}

void LayerInserter::configure() {
  if (realPeriod > 0) {
    throw ParamError("/realPeriod",
                     "an inserter cannot run by wall-clock time: the bodies would depend on the machine's speed; use "
                     "iterPeriod or virtPeriod");
  }
  if (!body_.is_object()) throw ParamError("/body", "'body' must be a body template object (shape, material, ...)");
  // The vertical axis is known only with the dimension: checked again in setup().
  for (int a = 0; a < 2; ++a) {
    if (!(max_[a] > min_[a])) {
      throw ParamError("/max/" + std::to_string(a), std::string("'max' must be larger than 'min' along ") + "xy"[a] +
                                                        " (min " + num(min_[a]) + ", max " + num(max_[a]) + ")");
    }
  }
}

std::vector<BodySource::Template> LayerInserter::bodyTemplates() const {
  return {{"/body", &body_, {{"n", 0.0}, {"layer", 0.0}, {"i", 0.0}}}};
}

std::string LayerInserter::doneEvent() const { return (label.empty() ? std::string(kTypeName) : label) + ".done"; }

void LayerInserter::setup(Scene& scene) {
  if (scene.insertion == nullptr) throw std::runtime_error("the kernel offers no body insertion to this scene");
  if (scene.dimension == 3 && !(max_.z() > min_.z())) {
    throw ParamError("/max/2", "'max' must be larger than 'min' along z in a 3D scene (min " + num(min_.z()) +
                                   ", max " + num(max_.z()) + ")");
  }
  if (!seeded_) {
    rng_.reseed(seed_ >= 0 ? static_cast<std::uint64_t>(seed_) : ownSeed(scene.seed));
    seeded_ = true;
  }
  ctx_ = scene.insertion->open(body_, "/body", rng_);
}

Real LayerInserter::topOf(const Scene& scene, int v, Real floor) const {
  const auto& b = scene.bodies;
  bool any = false;
  Real top = -std::numeric_limits<Real>::infinity();
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.isFixed(static_cast<BodyId>(i))) continue;
    const Real r = b.shape[i]->boundingRadius();
    // The bounding sphere: current (the AABBs may lag by the collider's Verlet distance),
    // and never below the AABB's top; for spheres it is the AABB's top.
    const Real t = std::isfinite(r) ? b.pos[i][v] + r : b.aabbMax[i][v];
    top = std::max(top, t);
    any = true;
  }
  return any ? top : floor;
}

std::vector<LayerInserter::Obstacle> LayerInserter::obstacles(Scene& scene, const Vector3r& lo,
                                                              const Vector3r& hi) const {
  auto& b = scene.bodies;
  std::vector<Obstacle> out;
  const Vector3r glo = lo.array() - gap_, ghi = hi.array() + gap_;
  for (std::size_t i = 0; i < b.size(); ++i) {
    Obstacle o;
    const Real r = b.shape[i]->boundingRadius();
    if (std::isfinite(r)) {
      o.centre = b.pos[i];
      o.radius = r;
      o.lo = b.pos[i].array() - r;
      o.hi = b.pos[i].array() + r;
    } else {
      // Unbounded shapes (walls) do not move: their exact AABB, from their bound functor
      // (the collider may not have run yet).
      const auto st = static_cast<std::size_t>(b.shapeType[i]);
      if (st < scene.boundFunctors.size() && scene.boundFunctors[st] != nullptr)
        scene.boundFunctors[st]->invoke(scene, static_cast<BodyId>(i));
      o.lo = b.aabbMin[i];
      o.hi = b.aabbMax[i];
    }
    if ((o.hi.array() < glo.array()).any() || (o.lo.array() > ghi.array()).any()) continue;
    out.push_back(o);
  }
  return out;
}

void LayerInserter::run(Scene& scene) {
  if (inserted_ >= total_) {
    dead = true;
    return;
  }
  if (!ctx_) setup(scene);
  const int dim = scene.dimension;
  const int v = dim == 3 ? 2 : 1;  // the vertical axis
  Vector3r lo = min_, hi = max_;
  if (height_ > 0) {
    lo[v] = topOf(scene, v, min_[v]);
    hi[v] = std::min(lo[v] + height_, max_[v]);
  }
  if (dim == 2) lo.z() = hi.z() = 0;
  lastFloor_ = lo[v];
  const std::vector<Obstacle> near = obstacles(scene, lo, hi);
  struct Placed {
    Vector3r p;
    Real r;
  };
  std::vector<Placed> placed;
  const long long want = std::min(count_, total_ - inserted_);
  long long attempts = 0;
  std::string shortfall;
  const Vector3r centre = 0.5 * (lo + hi);

  auto free = [&](const Vector3r& p, Real r) {
    for (const auto& q : placed) {
      const Real limit = r + q.r + gap_;
      if ((q.p - p).squaredNorm() < limit * limit) return false;
    }
    for (const auto& o : near) {
      if (o.radius >= 0) {
        const Real limit = r + o.radius + gap_;
        if ((o.centre - p).squaredNorm() < limit * limit) return false;
      } else {
        const Real limit = r + gap_;
        if (boxDistance2(p, o.lo, o.hi) < limit * limit) return false;
      }
    }
    return true;
  };

  while (static_cast<long long>(placed.size()) < want && attempts < maxAttempts_) {
    const auto k = static_cast<double>(placed.size());
    const GeneratorContext::Variables vars = {
        {"n", static_cast<double>(inserted_)}, {"layer", static_cast<double>(calls_)}, {"i", k}};
    // As RandomBox: build once for the bounding radius, then rebuild at the accepted point
    // from the same random state, so the body keeps its size through rejections.
    const Rng before = rng_;
    ctx_->emit(centre, vars);
    const Real r = ctx_->lastBoundingRadius();
    ctx_->retractLast();
    if (!std::isfinite(r) || r < 0) {
      throw ParamError("/body", "the template's shape is unbounded (bounding radius " + num(r) +
                                    "): an inserter places bounded bodies only");
    }
    Vector3r clo = lo, chi = hi;
    bool fits = true;
    for (int a = 0; a < dim; ++a) {
      clo[a] += r + gap_;
      chi[a] -= r + gap_;
      if (clo[a] > chi[a]) fits = false;
    }
    if (!fits) {
      shortfall = "a body of bounding radius " + num(r) + " does not fit in the region (" + num(hi[v] - lo[v]) +
                  " m high with the gap)";
      break;
    }
    bool done = false;
    while (!done && attempts < maxAttempts_) {
      Vector3r p = Vector3r::Zero();
      for (int a = 0; a < dim; ++a) p[a] = rng_.uniform(clo[a], chi[a]);
      ++attempts;
      if (!free(p, r)) continue;
      const Rng after = rng_;
      rng_ = before;
      ctx_->emit(p, vars);
      rng_ = after;
      placed.push_back({p, r});
      ++inserted_;
      done = true;
    }
  }
  lastPlaced_ = static_cast<long long>(placed.size());
  ++calls_;
  const std::string name = label.empty() ? std::string(kTypeName) : "LayerInserter '" + label + "'";
  std::string msg = name + ": step " + std::to_string(scene.iter) + ": placed " + std::to_string(lastPlaced_) + " of " +
                    std::to_string(want) + (want == 1 ? " body" : " bodies") + " (" + std::to_string(attempts) +
                    " candidate positions) between " + "xyz"[v] + " = " + num(lo[v]) + " and " + num(hi[v]) + "; " +
                    std::to_string(inserted_) + " of " + std::to_string(total_) + " in";
  if (!shortfall.empty()) msg += "; " + shortfall;
  log::info(msg);
  if (inserted_ >= total_) {
    dead = true;
    scene.raise(doneEvent());
    log::info(name + ": all " + std::to_string(total_) + " bodies in; raised " + doneEvent());
  }
}

void LayerInserter::saveState(nlohmann::json& out) const {
  PeriodicEngine::saveState(out);
  const Rng::State s = rng_.state();
  out["rng"] = {
      {"words", {s.words[0], s.words[1], s.words[2], s.words[3]}}, {"spare", s.spare}, {"haveSpare", s.haveSpare}};
  out["inserted"] = inserted_;
  out["calls"] = calls_;
  out["seeded"] = seeded_;
  out["lastPlaced"] = lastPlaced_;
  out["lastFloor"] = lastFloor_;
}

void LayerInserter::loadState(const nlohmann::json& in) {
  PeriodicEngine::loadState(in);
  const nlohmann::json& r = state::at(in, "rng");
  Rng::State s;
  std::vector<std::uint64_t> words;
  state::get(r, "words", words);
  if (words.size() != 4) throw std::runtime_error("state 'rng.words' must hold 4 words");
  for (std::size_t k = 0; k < 4; ++k) s.words[k] = words[k];
  state::get(r, "spare", s.spare);
  state::get(r, "haveSpare", s.haveSpare);
  rng_.setState(s);
  state::get(in, "inserted", inserted_);
  state::get(in, "calls", calls_);
  state::get(in, "seeded", seeded_);
  state::get(in, "lastPlaced", lastPlaced_);
  state::get(in, "lastFloor", lastFloor_);
}

}  // namespace sudodem

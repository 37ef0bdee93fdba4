// SPDX-License-Identifier: GPL-3.0-or-later
#include "RandomBox.hpp"

#include "sudodem/ParamError.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace sudodem {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

/// Bounding spheres placed so far, hashed by the cell of their centre on a uniform grid
/// whose cell is about one sphere diameter plus the gap, so that a candidate is compared
/// with its neighbours only.
class PlacedSpheres {
 public:
  /// `flat`: every centre has the same z (a 2D scene), so the grid is one layer.
  PlacedSpheres(Real gap, Real fallbackCell, bool flat) : gap_(gap), fallbackCell_(fallbackCell), flat_(flat) {}

  /// Whether a sphere (p, r) would come closer than the gap to a placed one.
  bool conflicts(const Vector3r& p, Real r) const {
    if (centres_.empty()) return false;
    // Any sphere closer than the gap has its centre within `reach` of p along every axis.
    const Real reach = r + gap_ + maxRadius_;
    long long lo[3], hi[3];
    double cells = 1;
    for (int a = 0; a < 3; ++a) {
      const bool single = a == 2 && flat_;
      lo[a] = cellOf(single ? p[a] : p[a] - reach);
      hi[a] = cellOf(single ? p[a] : p[a] + reach);
      cells *= static_cast<double>(hi[a] - lo[a] + 1);
    }
    // A candidate far larger than the cells: testing every sphere is cheaper.
    if (cells > static_cast<double>(centres_.size())) {
      for (std::size_t s = 0; s < centres_.size(); ++s) {
        if (tooClose(s, p, r)) return true;
      }
      return false;
    }
    for (long long cz = lo[2]; cz <= hi[2]; ++cz) {
      for (long long cy = lo[1]; cy <= hi[1]; ++cy) {
        for (long long cx = lo[0]; cx <= hi[0]; ++cx) {
          auto it = cells_.find(key(cx, cy, cz));
          if (it == cells_.end()) continue;
          for (const std::uint32_t s : it->second) {
            if (tooClose(s, p, r)) return true;
          }
        }
      }
    }
    return false;
  }

  void insert(const Vector3r& p, Real r) {
    centres_.push_back(p);
    radii_.push_back(r);
    maxRadius_ = std::max(maxRadius_, r);
    // Cells much smaller than the largest sphere make queries visit many cells: regrid.
    const Real wanted = 2 * maxRadius_ + gap_;
    if (cell_ == 0 || wanted > 2 * cell_) {
      cell_ = wanted > 0 ? wanted : fallbackCell_;
      cells_.clear();
      for (std::uint32_t s = 0; s < centres_.size(); ++s) add(s);
    } else {
      add(static_cast<std::uint32_t>(centres_.size() - 1));
    }
  }

 private:
  bool tooClose(std::size_t s, const Vector3r& p, Real r) const {
    const Real limit = r + radii_[s] + gap_;
    return (centres_[s] - p).squaredNorm() < limit * limit;
  }
  void add(std::uint32_t s) {
    const Vector3r& c = centres_[s];
    cells_[key(cellOf(c.x()), cellOf(c.y()), cellOf(c.z()))].push_back(s);
  }
  long long cellOf(Real x) const { return static_cast<long long>(std::floor(x / cell_)); }
  /// 21 bits per axis; distant cells may share a key, which costs a few distance tests only.
  static std::uint64_t key(long long x, long long y, long long z) {
    constexpr std::uint64_t m = (1u << 21) - 1;
    return (static_cast<std::uint64_t>(x) & m) | ((static_cast<std::uint64_t>(y) & m) << 21) |
           ((static_cast<std::uint64_t>(z) & m) << 42);
  }

  Real gap_;
  Real fallbackCell_;
  bool flat_;
  Real cell_ = 0;
  Real maxRadius_ = 0;
  std::vector<Vector3r> centres_;
  std::vector<Real> radii_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

/// Rejected candidate positions one generator entry may draw in total: an overfull box
/// then ends in seconds even with a large maxAttempts and count.
constexpr long long kRejectionBudget = 100'000'000;

constexpr double kPi = 3.14159265358979323846;

/// Volume (area in 2D) of a sphere (disk) of radius r.
double ballVolume(double r, bool flat) { return flat ? kPi * r * r : 4.0 / 3.0 * kPi * r * r * r; }

}  // namespace

void RandomBox::declare(Declaration<RandomBox>& d) {
  d.integer("count", &RandomBox::count_, 1,
            "number of bodies to place; the template may use the variable n (0-based body number)")
      .min(1)
      .required();
  d.vector3("min", &RandomBox::min_, {0, 0, 0}, "lower corner of the box (the z component is ignored in a 2D scene)")
      .units("m")
      .required();
  d.vector3("max", &RandomBox::max_, {0, 0, 0}, "upper corner of the box; larger than 'min' on every axis used")
      .units("m")
      .required();
  d.real("minGap", &RandomBox::minGap_, -1,
         "smallest allowed distance between the bounding spheres of two placed bodies; negative: overlaps allowed "
         "(positions are then not tested at all)")
      .units("m");
  d.integer("maxAttempts", &RandomBox::maxAttempts_, 1000,
            "candidate positions tried per body before placement fails; at most 1e8 rejected candidates in total per "
            "generator entry")
      .range(1, 1e8);
  d.boolean("keepInside", &RandomBox::keepInside_, true,
            "keep each body's bounding sphere inside the box (else only its centre)");
}

void RandomBox::configure() {
  static const char* axes[3] = {"x", "y", "z"};
  std::string problems, pointer;
  int bad = 0;
  for (int a = 0; a < 3; ++a) {
    // z may be flat: a 2D scene does not use it (checked again in generate()).
    if (a < 2 ? !(max_[a] > min_[a]) : !(max_[a] >= min_[a])) {
      if (!problems.empty()) problems += "; ";
      problems += std::string("'max' must be larger than 'min' along ") + axes[a] + " (min " + num(min_[a]) + ", max " +
                  num(max_[a]) + ")";
      pointer = ++bad == 1 ? "/max/" + std::to_string(a) : std::string("/max");
    }
  }
  if (!problems.empty()) throw ParamError(pointer, problems);
  if (count_ > std::numeric_limits<BodyId>::max()) {
    throw ParamError("/count", "'count' " + std::to_string(count_) + " is more bodies than a scene can hold");
  }
}

long long RandomBox::plannedBodies(int) const { return count_; }

void RandomBox::generate(GeneratorContext& ctx) const {
  const bool flat = ctx.dimension() == 2;
  const int axes = flat ? 2 : 3;
  if (!flat && !(max_.z() > min_.z())) {
    throw ParamError("/max/2", "'max' must be larger than 'min' along z in a 3D scene (min " + num(min_.z()) +
                                   ", max " + num(max_.z()) + ")");
  }
  Rng& rng = ctx.rng();
  auto draw = [&](const Vector3r& lo, const Vector3r& hi) {
    Vector3r p = Vector3r::Zero();
    for (int a = 0; a < axes; ++a) p[a] = rng.uniform(lo[a], hi[a]);
    return p;
  };

  // Overlaps allowed and centres anywhere in the box: no test, one emit per body.
  if (minGap_ < 0 && !keepInside_) {
    for (long long n = 0; n < count_; ++n) ctx.emit(draw(min_, max_), {{"n", static_cast<double>(n)}});
    return;
  }

  // Every body is first built once to learn its bounding radius, then retracted; positions
  // are drawn until one is free, and the body is rebuilt there from the same random state,
  // so it keeps its size and shape: rejections do not bias the size distribution.
  const Real extent = (max_ - min_).head(axes).maxCoeff();
  PlacedSpheres placed(std::max<Real>(minGap_, 0), extent / 1024, flat);
  const Vector3r centre = 0.5 * (min_ + max_);
  // Spheres grown by half the gap are disjoint and lie in the box grown by half the gap
  // (plus the largest radius without keepInside): their summed volume bounds what fits,
  // whatever the packing, so a box too small is refused without drawing candidates.
  const Real halfGap = std::max<Real>(minGap_, 0) / 2;
  double solidVolume = 0;
  Real largest = 0;
  long long rejected = 0;
  for (long long n = 0; n < count_; ++n) {
    const GeneratorContext::Variables vars = {{"n", static_cast<double>(n)}};
    const Rng before = rng;
    ctx.emit(flat ? Vector3r(centre.x(), centre.y(), 0) : centre, vars);
    const Real r = ctx.lastBoundingRadius();
    ctx.retractLast();
    if (!std::isfinite(r) || r < 0) {
      throw ParamError("", "body " + std::to_string(n) + " has an unbounded shape (bounding radius " + num(r) +
                               "): RandomBox can place it only with keepInside false and minGap < 0");
    }
    Vector3r lo = min_, hi = max_;
    if (keepInside_) {
      for (int a = 0; a < axes; ++a) {
        lo[a] += r;
        hi[a] -= r;
        if (lo[a] > hi[a]) {
          throw ParamError("", "body " + std::to_string(n) + " (bounding radius " + num(r) +
                                   ") does not fit in the box along " + std::string(1, "xyz"[a]) + " (" +
                                   num(max_[a] - min_[a]) + " wide) with keepInside; placed " + std::to_string(n) +
                                   " of " + std::to_string(count_) + " bodies");
        }
      }
    }
    if (minGap_ >= 0) {
      largest = std::max(largest, r);
      const Real grow = halfGap + (keepInside_ ? 0 : largest);
      double room = 1;
      for (int a = 0; a < axes; ++a) room *= max_[a] - min_[a] + 2 * grow;
      const double need = solidVolume + ballVolume(r + halfGap, flat);
      if (need > room) {
        throw ParamError("", "placed " + std::to_string(n) + " of " + std::to_string(count_) +
                                 " bodies: the box cannot hold body " + std::to_string(n) + " (bounding radius " +
                                 num(r) + "): the bounding spheres grown by minGap/2 would fill " + num(need) + " of " +
                                 num(room) + (flat ? " m^2" : " m^3") +
                                 " even without gaps; enlarge the box, lower 'count' or 'minGap'");
      }
      solidVolume = need;
    }
    bool done = false;
    for (long long attempt = 0; attempt < maxAttempts_ && !done; ++attempt) {
      const Vector3r p = draw(lo, hi);
      if (minGap_ >= 0 && placed.conflicts(p, r)) {
        if (++rejected >= kRejectionBudget) {
          throw ParamError("", "placed " + std::to_string(n) + " of " + std::to_string(count_) +
                                   " bodies: gave up after " + std::to_string(kRejectionBudget) +
                                   " rejected candidate positions in total (the limit per generator entry); the "
                                   "box is too full: enlarge the box, lower 'count' or 'minGap'");
        }
        continue;
      }
      const Rng after = rng;  // the stream continues from here for the next body
      rng = before;
      ctx.emit(p, vars);
      rng = after;
      if (minGap_ >= 0) placed.insert(p, r);
      done = true;
    }
    if (!done) {
      throw ParamError("", "placed " + std::to_string(n) + " of " + std::to_string(count_) +
                               " bodies: no free position for body " + std::to_string(n) + " (bounding radius " +
                               num(r) + ") in " + std::to_string(maxAttempts_) +
                               " attempts (maxAttempts); enlarge the box, lower 'count' or 'minGap', or raise "
                               "'maxAttempts'");
    }
  }
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "CellGrid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sudodem {

bool CellGrid::build(const std::vector<Vector3r>& lo, const std::vector<Vector3r>& hi, std::size_t maxCells,
                     Real sizeRatio) {
  const std::size_t n = lo.size();
  cellOf_.assign(n, -1);
  large_.clear();
  cellStart_.clear();
  cellBodies_.clear();
  h_ = 0;
  // Cell indices are 32-bit.
  maxCells = std::min<std::size_t>(maxCells, static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) - 1);

  auto size = [&](std::size_t i) { return (hi[i] - lo[i]).maxCoeff(); };
  extent_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const Real e = size(i);
    if (std::isfinite(e) && lo[i].allFinite()) extent_.push_back(e);
  }
  if (extent_.empty()) return false;
  const auto mid = extent_.begin() + static_cast<std::ptrdiff_t>(extent_.size() / 2);
  std::nth_element(extent_.begin(), mid, extent_.end());
  const Real limit = sizeRatio * *mid;

  Real h = 0;
  Vector3r origin = Vector3r::Constant(std::numeric_limits<Real>::infinity());
  Vector3r top = -origin;
  for (std::size_t i = 0; i < n; ++i) {
    const Real e = size(i);
    if (!(e <= limit) || !lo[i].allFinite()) continue;
    h = std::max(h, e);
    origin = origin.cwiseMin(lo[i]);
    top = top.cwiseMax(lo[i]);
  }
  if (!(h > 0)) return false;
  origin_ = origin;
  // Slightly wider than the widest binned box, so that rounding in the cell index can
  // never put two overlapping boxes two cells apart.
  h *= 1 + 1e-6;

  double cells = 1;
  std::size_t dims[3];
  for (int a = 0; a < 3; ++a) {
    const double d = std::floor((top[a] - origin[a]) / h) + 1;
    if (!(d < static_cast<double>(maxCells) + 1)) return false;
    dims[a] = static_cast<std::size_t>(d);
    cells *= d;
  }
  if (cells > static_cast<double>(maxCells)) return false;
  h_ = h;
  for (int a = 0; a < 3; ++a) dims_[a] = dims[a];
  const auto numCells = static_cast<std::size_t>(cells);

  // Counting sort by cell; bodies are visited in id order, so each cell lists its
  // occupants by ascending id.
  cellStart_.assign(numCells + 1, 0);
  const Real inv = 1 / h;
  for (std::size_t i = 0; i < n; ++i) {
    const Real e = size(i);
    if (!(e <= limit) || !lo[i].allFinite()) {
      large_.push_back(static_cast<BodyId>(i));
      continue;
    }
    std::size_t idx[3];
    for (int a = 0; a < 3; ++a) {
      // Clamped: rounding of a corner on the top face must not leave the grid.
      const auto k = static_cast<std::size_t>(std::max(Real(0), std::floor((lo[i][a] - origin[a]) * inv)));
      idx[a] = std::min(k, dims_[a] - 1);
    }
    const std::size_t c = idx[0] + dims_[0] * (idx[1] + dims_[1] * idx[2]);
    cellOf_[i] = static_cast<std::int32_t>(c);
    ++cellStart_[c + 1];
  }
  for (std::size_t c = 0; c < numCells; ++c) cellStart_[c + 1] += cellStart_[c];
  cellBodies_.resize(cellStart_[numCells]);
  std::vector<std::uint32_t>& fill = fill_;
  fill.assign(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (cellOf_[i] < 0) continue;
    cellBodies_[fill[static_cast<std::size_t>(cellOf_[i])]++] = static_cast<BodyId>(i);
  }
  const std::size_t m = cellBodies_.size();
  for (auto* v : {&loX_, &hiX_, &loY_, &hiY_, &loZ_, &hiZ_}) v->resize(m);
  for (std::size_t s = 0; s < m; ++s) {
    const auto i = static_cast<std::size_t>(cellBodies_[s]);
    loX_[s] = lo[i][0];
    hiX_[s] = hi[i][0];
    loY_[s] = lo[i][1];
    hiY_[s] = hi[i][1];
    loZ_[s] = lo[i][2];
    hiZ_[s] = hi[i][2];
  }
  return true;
}

namespace {

constexpr Real kInf = std::numeric_limits<Real>::infinity();

std::uint64_t pairKey(BodyId a, BodyId b) {
  // Ids are non-negative: unsigned order is theirs (and min/max without a branch).
  const auto ua = static_cast<std::uint64_t>(static_cast<std::uint32_t>(a));
  const auto ub = static_cast<std::uint64_t>(static_cast<std::uint32_t>(b));
  return (std::min(ua, ub) << 32) | std::max(ua, ub);
}

// Room for `more` keys after the first `used` of out (grown by doubling; the vector is kept
// across runs, so a run after the first rarely grows it).
std::uint64_t* reserveKeys(std::vector<std::uint64_t>& out, std::size_t used, std::size_t more) {
  if (out.size() < used + more) out.resize(std::max(used + more, 2 * out.size()));
  return out.data() + used;
}

}  // namespace

void CellGrid::bindSpheres(const std::vector<Vector3r>& centre, const std::vector<Real>& reach,
                           const std::vector<std::uint8_t>& fixed) {
  const std::size_t m = cellBodies_.size();
  cen_.resize(m);
  reach_.resize(m);
  fixed_.resize(m);
  for (std::size_t s = 0; s < m; ++s) {
    const auto i = static_cast<std::size_t>(cellBodies_[s]);
    cen_[s] = centre[i];
    // The collider counts spheres of an infinite or undefined (NaN) reach as overlapping
    // every other; an infinite reach gives that in the plain test (the centres of binned
    // bodies are finite).
    reach_[s] = reach[i] < kInf ? reach[i] : kInf;
    fixed_[s] = fixed[i];
  }
}

void CellGrid::collectPairs(std::size_t first, std::size_t last, std::vector<std::uint64_t>& out) const {
  const std::size_t dx = dims_[0], dy = dims_[1], dz = dims_[2];
  std::size_t used = 0;
  for (std::size_t c = first; c < last; ++c) {
    const std::uint32_t own0 = cellStart_[c], own1 = cellStart_[c + 1];
    if (own0 == own1) continue;
    const std::size_t x = c % dx, y = (c / dx) % dy, z = c / (dx * dy);
    const std::size_t xa = x > 0 ? x - 1 : 0, xb = x + 1 < dx ? x + 1 : x;
    // The half stencil as runs of slots, the same for every body of the cell: the rest of
    // this cell and the next one along x, the row y + 1 and the three rows of layer z + 1
    // (three cells along x each, consecutive in bin order).
    const std::uint32_t ownEnd = cellStart_[c - x + xb + 1];
    std::uint32_t runBegin[4], runEnd[4];
    std::size_t runs = 0;
    auto addRow = [&](std::size_t yy, std::size_t zz) {
      const std::size_t row = dx * (yy + dy * zz);
      runBegin[runs] = cellStart_[row + xa];
      runEnd[runs] = cellStart_[row + xb + 1];
      ++runs;
    };
    if (y + 1 < dy) addRow(y + 1, z);
    if (z + 1 < dz) {
      for (std::size_t yy = y > 0 ? y - 1 : 0; yy <= std::min(y + 1, dy - 1); ++yy) addRow(yy, z + 1);
    }
    std::size_t most = ownEnd - own0;
    for (std::size_t r = 0; r < runs; ++r) most += runEnd[r] - runBegin[r];
    for (std::uint32_t s = own0; s < own1; ++s) {
      std::uint64_t* o = reserveKeys(out, used, most);
      const Vector3r cs = cen_[s];
      const Real rs = reach_[s];
      // First the spheres (reaches infinite where the collider's test always passes, see
      // bindSpheres), the candidates' slots kept in place of their keys; then the boxes and
      // the fixed flags of the few that passed. Both passes without a branch.
      std::size_t j = 0;
      auto sphere = [&](std::uint32_t t) {
        const Real rt = reach_[t];
        o[j] = t;
        j += static_cast<std::size_t>((cs - cen_[t]).squaredNorm() <= (rs + rt) * (rs + rt));
      };
      for (std::uint32_t t = s + 1; t < ownEnd; ++t) sphere(t);
      for (std::size_t r = 0; r < runs; ++r) {
        for (std::uint32_t t = runBegin[r]; t < runEnd[r]; ++t) sphere(t);
      }
      const Real x0 = loX_[s], x1 = hiX_[s], y0 = loY_[s], y1 = hiY_[s], z0 = loZ_[s], z1 = hiZ_[s];
      const std::uint8_t fs = fixed_[s];
      const BodyId id = cellBodies_[s];
      std::size_t k = 0;
      for (std::size_t q = 0; q < j; ++q) {
        const auto t = static_cast<std::uint32_t>(o[q]);
        const bool box =
            (loX_[t] <= x1) & (x0 <= hiX_[t]) & (loY_[t] <= y1) & (y0 <= hiY_[t]) & (loZ_[t] <= z1) & (z0 <= hiZ_[t]);
        const bool free = (fs & fixed_[t]) == 0;
        o[k] = pairKey(id, cellBodies_[t]);
        k += static_cast<std::size_t>(box & free);
      }
      used += k;
    }
  }
  out.resize(used);
}

void CellGrid::collectPairsWith(BodyId id, const Vector3r& lo, const Vector3r& hi, const Vector3r& centre, Real reach,
                                bool fixed, std::vector<std::uint64_t>& out) const {
  if (numCells() == 0) return;
  // Binned boxes are narrower than a cell: one overlapping [lo, hi] has its lower corner in
  // [lo - h, hi]. One cell more on each side covers the rounding of the cell index.
  std::size_t from[3], to[3];
  const Real inv = 1 / h_;
  auto cell = [&](Real x, int a) -> long long {
    const Real f = std::floor((x - origin_[a]) * inv);
    if (!(f >= 0)) return 0;  // below the grid, -inf or NaN
    const auto top = static_cast<Real>(dims_[a] - 1);
    return f > top ? static_cast<long long>(dims_[a] - 1) : static_cast<long long>(f);
  };
  for (int a = 0; a < 3; ++a) {
    if (lo[a] - h_ > origin_[a] + h_ * static_cast<Real>(dims_[a]) || hi[a] < origin_[a] - h_) return;
    from[a] = static_cast<std::size_t>(std::max(0LL, cell(lo[a] - h_, a) - 1));
    to[a] = static_cast<std::size_t>(std::min(static_cast<long long>(dims_[a] - 1), cell(hi[a], a) + 1));
  }
  const bool rInf = !(reach < kInf);
  std::size_t used = out.size();
  for (std::size_t z = from[2]; z <= to[2]; ++z) {
    for (std::size_t y = from[1]; y <= to[1]; ++y) {
      const std::size_t row = dims_[0] * (y + dims_[1] * z);
      const std::uint32_t begin = cellStart_[row + from[0]], end = cellStart_[row + to[0] + 1];
      if (begin >= end) continue;
      std::uint64_t* o = reserveKeys(out, used, end - begin);
      std::size_t k = 0;
      for (std::uint32_t t = begin; t < end; ++t) {
        const bool box = (loX_[t] <= hi[0]) & (lo[0] <= hiX_[t]) & (loY_[t] <= hi[1]) & (lo[1] <= hiY_[t]) &
                         (loZ_[t] <= hi[2]) & (lo[2] <= hiZ_[t]);
        const Real rt = reach_[t];
        const bool sphere = rInf | !(rt < kInf) | ((centre - cen_[t]).squaredNorm() <= (reach + rt) * (reach + rt));
        const bool free = !(fixed && fixed_[t] != 0);
        o[k] = pairKey(id, cellBodies_[t]);
        k += static_cast<std::size_t>(box & sphere & free);
      }
      used += k;
    }
  }
  out.resize(used);
}

double CellGrid::candidatePairs() const {
  const std::size_t numCells = this->numCells();
  if (numCells == 0) return 0;
  double sum = 0;
  auto count = [&](std::size_t c) { return static_cast<double>(cellStart_[c + 1] - cellStart_[c]); };
  for (std::size_t z = 0; z < dims_[2]; ++z) {
    for (std::size_t y = 0; y < dims_[1]; ++y) {
      for (std::size_t x = 0; x < dims_[0]; ++x) {
        const std::size_t c = x + dims_[0] * (y + dims_[1] * z);
        const double own = count(c);
        if (own == 0) continue;
        double around = 0;
        const std::size_t x0 = x > 0 ? x - 1 : 0, x1 = x + 1 < dims_[0] ? x + 1 : x;
        for (std::size_t zz = z > 0 ? z - 1 : 0; zz <= std::min(z + 1, dims_[2] - 1); ++zz) {
          for (std::size_t yy = y > 0 ? y - 1 : 0; yy <= std::min(y + 1, dims_[1] - 1); ++yy) {
            const std::size_t row = dims_[0] * (yy + dims_[1] * zz);
            around += static_cast<double>(cellStart_[row + x1 + 1] - cellStart_[row + x0]);
          }
        }
        sum += own * around;
      }
    }
  }
  return 0.5 * sum;
}

std::size_t CellGrid::memoryBytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return bytes(cellOf_) + bytes(cellStart_) + bytes(cellBodies_) + bytes(large_) + bytes(extent_) + bytes(fill_) +
         6 * bytes(loX_) + bytes(cen_) + bytes(reach_) + bytes(fixed_);
}

}  // namespace sudodem

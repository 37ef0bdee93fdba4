// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/ConvexContact.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>

// GJK on the Minkowski difference D = B - A of the two cores (a point w = pb - pa of D keeps
// the support points it came from, so barycentric sums give the witness points), with the
// signed-volumes distance sub-algorithm of Montanari, Petrinic & Barbieri (ACM TOG 36(3),
// 2017); EPA on D when the cores overlap. The closest point v of D to the origin points from
// body 1 to body 2 (v = pb - pa); the penetration direction of overlapping cores is minus the
// outward normal of D's face nearest to the origin.

namespace sudodem::convex {

Vector3r PlacedShape::support(const Vector3r& d, int& hint) const {
  return pos + R * shape->supportPointFrom(R.transpose() * d, hint);
}

namespace {

constexpr Real kInf = std::numeric_limits<Real>::infinity();

struct Vertex {
  Vector3r w, pa, pb;
};

/// The point of D farthest along d (d from body 1 to body 2 counts positive for body 2).
inline Vertex supportD(const PlacedShape& a, const PlacedShape& b, const Vector3r& d, int& h1, int& h2) {
  Vertex s;
  if (a.pairSupport != nullptr && a.pairSupport == b.pairSupport) {
    a.pairSupport(a, -d, b, d, s.pa, s.pb);
  } else {
    s.pb = b.support(d, h2);
    s.pa = a.support(-d, h1);
  }
  s.w = s.pb - s.pa;
  return s;
}

/// supportD with the two support points also in the bodies' own frames, as the shapes gave
/// them (GJK keeps them in its warm start: taking them back from the placed points cost two
/// rotations a vertex and rounded them anew every step). Same placed points as supportD.
inline Vertex supportLocal(const PlacedShape& a, const PlacedShape& b, const Vector3r& d, int& h1, int& h2,
                           Vector3r& la, Vector3r& lb) {
  Vertex s;
  lb = b.shape->supportPointFrom(b.R.transpose() * d, h2);
  s.pb = b.pos + b.R * lb;
  la = a.shape->supportPointFrom(a.R.transpose() * Vector3r(-d), h1);
  s.pa = a.pos + a.R * la;
  s.w = s.pb - s.pa;
  return s;
}

inline bool sameSign(Real a, Real b) { return (a > 0 && b > 0) || (a < 0 && b < 0); }

/// Closest point of a sub-simplex to the origin: the vertices (indices into the caller's
/// array) that carry it and their barycentric weights.
struct Closest {
  int n = 0;
  int idx[4] = {0, 0, 0, 0};
  Real lambda[4] = {0, 0, 0, 0};
  Vector3r v = Vector3r::Zero();
  Real vv = kInf;
};

void closestVertex(const Vector3r* w, int i, Closest& r) {
  r.n = 1;
  r.idx[0] = i;
  r.lambda[0] = 1;
  r.v = w[i];
  r.vv = w[i].squaredNorm();
}

void keepBetter(const Closest& c, Closest& best) {
  if (c.vv < best.vv) best = c;
}

void closestSegment(const Vector3r* w, int i0, int i1, Closest& r) {
  const Vector3r t = w[i1] - w[i0];
  const Real tt = t.squaredNorm();
  const Real s = -w[i0].dot(t);  // the projection's parameter times tt
  if (!(tt > 0) || s <= 0) return closestVertex(w, i0, r);
  if (s >= tt) return closestVertex(w, i1, r);
  const Real l1 = s / tt;
  r.n = 2;
  r.idx[0] = i0;
  r.idx[1] = i1;
  r.lambda[0] = 1 - l1;
  r.lambda[1] = l1;
  r.v = r.lambda[0] * w[i0] + l1 * w[i1];
  r.vv = r.v.squaredNorm();
}

// S2D: the origin's projection on the plane, then signed areas in the coordinate plane where
// the triangle's projection is largest; a sign that differs from the whole triangle's sends
// the search to the edge opposite that vertex (a degenerate triangle fails every test).
void closestTriangle(const Vector3r* w, int i0, int i1, int i2, Closest& r) {
  const Vector3r& s0 = w[i0];
  const Vector3r& s1 = w[i1];
  const Vector3r& s2 = w[i2];
  const Vector3r n = (s1 - s0).cross(s2 - s0);
  const Real nn = n.squaredNorm();
  bool fail[3] = {true, true, true};
  if (nn > 0) {
    const Vector3r p = n * (s0.dot(n) / nn);
    int I = 0;
    n.cwiseAbs().maxCoeff(&I);
    const int j = (I + 1) % 3, k = (I + 2) % 3;
    const auto area = [j, k](const Vector3r& a, const Vector3r& b, const Vector3r& c) {
      return (b[j] - a[j]) * (c[k] - a[k]) - (b[k] - a[k]) * (c[j] - a[j]);
    };
    const Real mu = n[I];
    const Real c[3] = {area(p, s1, s2), area(s0, p, s2), area(s0, s1, p)};
    for (int m = 0; m < 3; ++m) fail[m] = !sameSign(mu, c[m]);
    if (!fail[0] && !fail[1] && !fail[2]) {
      const Real sum = c[0] + c[1] + c[2];
      r.n = 3;
      r.idx[0] = i0;
      r.idx[1] = i1;
      r.idx[2] = i2;
      for (int m = 0; m < 3; ++m) r.lambda[m] = c[m] / sum;
      r.v = r.lambda[0] * s0 + r.lambda[1] * s1 + r.lambda[2] * s2;
      r.vv = r.v.squaredNorm();
      return;
    }
  }
  const int ids[3] = {i0, i1, i2};
  r.vv = kInf;
  for (int m = 0; m < 3; ++m) {
    if (!fail[m]) continue;
    Closest c;
    closestSegment(w, ids[(m + 1) % 3], ids[(m + 2) % 3], c);
    keepBetter(c, r);
  }
}

inline Real volume6(const Vector3r& a, const Vector3r& b, const Vector3r& c, const Vector3r& d) {
  return (b - a).dot((c - a).cross(d - a));
}

// S3D: the origin's barycentric coordinates are signed volumes with one vertex replaced by
// the origin; where a sign differs from the tetrahedron's, the face opposite is searched.
void closestTetrahedron(const Vector3r* w, Closest& r) {
  const Vector3r o = Vector3r::Zero();
  const Real mu = volume6(w[0], w[1], w[2], w[3]);
  const Real c[4] = {volume6(o, w[1], w[2], w[3]), volume6(w[0], o, w[2], w[3]), volume6(w[0], w[1], o, w[3]),
                     volume6(w[0], w[1], w[2], o)};
  bool fail[4];
  for (int m = 0; m < 4; ++m) fail[m] = !sameSign(mu, c[m]);
  if (!fail[0] && !fail[1] && !fail[2] && !fail[3]) {
    const Real sum = c[0] + c[1] + c[2] + c[3];
    r.n = 4;
    for (int m = 0; m < 4; ++m) {
      r.idx[m] = m;
      r.lambda[m] = c[m] / sum;
    }
    r.v = Vector3r::Zero();
    r.vv = 0;
    return;
  }
  static constexpr int kFace[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  r.vv = kInf;
  for (int m = 0; m < 4; ++m) {
    if (!fail[m]) continue;
    Closest t;
    closestTriangle(w, kFace[m][0], kFace[m][1], kFace[m][2], t);
    keepBetter(t, r);
  }
}

void closestSimplex(const Vector3r* w, int n, Closest& r) {
  switch (n) {
    case 1:
      closestVertex(w, 0, r);
      break;
    case 2:
      closestSegment(w, 0, 1, r);
      break;
    case 3:
      closestTriangle(w, 0, 1, 2, r);
      break;
    default:
      closestTetrahedron(w, r);
      break;
  }
}

struct Simplex {
  int n = 0;
  Vector3r w[4], pa[4], pb[4];
  Vector3r la[4], lb[4];  ///< pa, pb in the bodies' own frames (GJK only; EPA does not read them)
  Real lambda[4] = {1, 0, 0, 0};

  void push(const Vertex& s, const Vector3r& localA, const Vector3r& localB) {
    w[n] = s.w;
    pa[n] = s.pa;
    pb[n] = s.pb;
    la[n] = localA;
    lb[n] = localB;
    ++n;
  }
  /// Keep the vertices that carry the closest point, in the order the sub-algorithm gave.
  void reduceTo(const Closest& c) {
    // The usual answer of a warm search keeps the vertices where they are (the moved simplex
    // still carries the closest point): only the weights change, the five arrays stay.
    int kept = 0;
    while (kept < c.n && c.idx[kept] == kept) ++kept;
    if (kept == c.n) {
      for (int m = 0; m < c.n; ++m) lambda[m] = c.lambda[m];
      n = c.n;
      return;
    }
    Vector3r w2[4], pa2[4], pb2[4], la2[4], lb2[4];
    for (int m = 0; m < c.n; ++m) {
      w2[m] = w[c.idx[m]];
      pa2[m] = pa[c.idx[m]];
      pb2[m] = pb[c.idx[m]];
      la2[m] = la[c.idx[m]];
      lb2[m] = lb[c.idx[m]];
    }
    for (int m = 0; m < c.n; ++m) {
      w[m] = w2[m];
      pa[m] = pa2[m];
      pb[m] = pb2[m];
      la[m] = la2[m];
      lb[m] = lb2[m];
      lambda[m] = c.lambda[m];
    }
    n = c.n;
  }
  void witnesses(Vector3r& a, Vector3r& b) const {
    a = Vector3r::Zero();
    b = Vector3r::Zero();
    for (int m = 0; m < n; ++m) {
      a += lambda[m] * pa[m];
      b += lambda[m] * pb[m];
    }
  }
};

void countIf(Counters* counters, std::atomic<std::int64_t> Counters::*which) {
  if (counters != nullptr) (counters->*which).fetch_add(1, std::memory_order_relaxed);
}

/// Keep a simplex vertex for the next call in the bodies' own frames.
inline void cache(const PlacedShape& a, const PlacedShape& b, const Vector3r& pa, const Vector3r& pb, int m,
                  WarmStart& warm) {
  warm.local1[m] = a.R.transpose() * (pa - a.pos);
  warm.local2[m] = b.R.transpose() * (pb - b.pos);
}

/// Fill the rounded-body fields from the core witness points and the unit normal.
void finish(const PlacedShape& a, const PlacedShape& b, Real coreDistance, const Vector3r& n, const Vector3r& pa,
            const Vector3r& pb, Result& res) {
  res.coreDistance = coreDistance;
  res.depth = a.margin + b.margin - coreDistance;
  res.touching = res.depth > 0;
  res.normal = n;
  res.point1 = pa + a.margin * n;
  res.point2 = pb - b.margin * n;
}

// ---------------------------------------------------------------------------------------
// EPA

constexpr int kMaxVerts = 160;
constexpr int kMaxFaces = 2 * kMaxVerts;  // a closed triangulated polytope has 2V - 4 faces
constexpr int kMaxEdges = 3 * kMaxFaces;
constexpr int kEdgeWords = (kMaxVerts + 63) / 64;
/// Faces within this fraction of the tolerance below a new EPA vertex count as seen by it.
constexpr Real kCoplanar = 1e-2;
/// A resumed polytope's retry when an expansion fails: faces within this many tolerances
/// below the new vertex count as seen (the distortion of a polytope placed again after a
/// step is some hundreds of tolerances in the benchmark of 0.1 cubes).
constexpr Real kResumeSeen = 300;

struct Face {
  int v[3];
  Vector3r m;  // outward unit normal
  Real d;      // signed distance of the plane from the origin (> 0: the origin is inside)
};

class Epa {
 public:
  Epa(const PlacedShape& a, const PlacedShape& b, int& h1, int& h2, Real tolAbs)
      : a_(a), b_(b), h1_(h1), h2_(h2), tolAbs_(tolAbs) {
    std::fill(std::begin(startOf_), std::end(startOf_), -1);
  }

  enum class Outcome { Converged, Capped, Stuck, Degenerate };

  /// Grow GJK's final simplex into a tetrahedron and expand it. On Degenerate (D is flat
  /// near the origin, no tetrahedron) `hintNormal()` is a normal of the flat set, if known.
  Outcome run(const Simplex& s, int maxIterations, int& iterations) {
    for (int m = 0; m < s.n; ++m) addVertex(Vertex{s.w[m], s.pa[m], s.pb[m]});
    if (!growToTetrahedron(iterations)) return Outcome::Degenerate;
    if (!initialFaces()) return Outcome::Degenerate;
    return iterate(maxIterations, iterations);
  }

  Outcome iterate(int maxIterations, int& iterations) {
    const int room = kMaxVerts - 1 - nv_;  // kMaxVerts - 5 from GJK's tetrahedron
    const int cap = maxIterations < room ? maxIterations : room;
    for (int it = 0;; ++it) {
      best_ = closestFace();
      if (best_ < 0) return Outcome::Degenerate;
      if (it >= cap) return Outcome::Capped;
      const Face& f = faces_[best_];
      const Vertex s2 = supportD(a_, b_, f.m, h1_, h2_);
      ++iterations;
      // The penetration lies between the nearest face's distance and the least support
      // value seen (the overlap along that face's normal).
      const Real h = f.m.dot(s2.w);
      if (h < upperH_) {
        upperH_ = h;
        upperM_ = f.m;
        upperS_ = s2;
      }
      if (upperH_ - f.d <= tolAbs_) return Outcome::Converged;
      if (!expand(s2, kCoplanar * tolAbs_, false)) {
        // A resumed polytope is its vertices placed with two bodies that moved differently: no
        // longer quite convex, and the faces the new point sees may not form a disc. Seeing
        // also the faces it lies less than kResumeSeen tolerances below mostly joins them
        // into one; the fan must then keep the origin strictly inside, so that the nearest
        // plane still bounds the penetration. (Else a new GJK/EPA, as before: 35 % fewer.)
        if (!resumed_ || !expand(s2, kResumeSeen * tolAbs_, true)) return Outcome::Stuck;
      }
    }
  }

  /// Place the cached polytope again (vertex pairs from the bodies' frames) and continue EPA
  /// from it. Degenerate: the cache is not usable (a face lost the origin from its inner side
  /// or turned over), nothing was evaluated.
  Outcome resume(const EpaCache& c, int maxIterations, int& iterations) {
    const int n = static_cast<int>(c.local1.size());
    if (n < 4 || n > kMaxVerts - 8 || static_cast<int>(c.faces.size()) > kMaxFaces) return Outcome::Degenerate;
    interior_ = Vector3r::Zero();
    for (int k = 0; k < n; ++k) {
      loc1_[k] = c.local1[k];
      loc2_[k] = c.local2[k];
      pa_[k] = a_.pos + a_.R * c.local1[k];
      pb_[k] = b_.pos + b_.R * c.local2[k];
      w_[k] = pb_[k] - pa_[k];
      interior_ += w_[k];
    }
    nv_ = n;
    nLocal_ = n;
    resumed_ = true;
    interior_ /= n;
    nf_ = 0;
    for (const auto& t : c.faces) {
      Face& f = faces_[nf_];
      if (!makeFace(t[0], t[1], t[2], f) || !(f.d > tolAbs_)) return Outcome::Degenerate;
      ++nf_;
    }
    return iterate(maxIterations, iterations);
  }

  /// The polytope into the cache (only the vertices the faces use, in the bodies' frames);
  /// false when it has more than maxVertices of them.
  bool save(EpaCache& c, int maxVertices) const {
    int map[kMaxVerts];
    for (int k = 0; k < nv_; ++k) map[k] = -1;
    int used = 0;
    for (int f = 0; f < nf_; ++f)
      for (int m : faces_[f].v)
        if (map[m] < 0) map[m] = used++;
    if (used > maxVertices || used > 255) return false;
    c.local1.resize(static_cast<std::size_t>(used));
    c.local2.resize(static_cast<std::size_t>(used));
    // The vertices placed from the cache keep their body points exactly (and need no
    // transformation back); only the new ones are turned into the bodies' frames.
    for (int k = 0; k < nv_; ++k) {
      if (map[k] < 0) continue;
      const auto slot = static_cast<std::size_t>(map[k]);
      if (k < nLocal_) {
        c.local1[slot] = loc1_[k];
        c.local2[slot] = loc2_[k];
      } else {
        c.local1[slot] = a_.R.transpose() * (pa_[k] - a_.pos);
        c.local2[slot] = b_.R.transpose() * (pb_[k] - b_.pos);
      }
    }
    c.faces.resize(static_cast<std::size_t>(nf_));
    for (int f = 0; f < nf_; ++f)
      for (int m = 0; m < 3; ++m)
        c.faces[static_cast<std::size_t>(f)][static_cast<std::size_t>(m)] =
            static_cast<std::uint8_t>(map[faces_[f].v[m]]);
    return true;
  }

  /// The face nearest the origin when run() stopped (not for Degenerate).
  const Face& bestFace() const { return faces_[best_]; }
  /// Witness points: the origin's projection on the best face in barycentric coordinates.
  /// A facet of D that is a polygon is split into coplanar triangles of (nearly) equal
  /// distance, and the best may not be the one the projection falls in: the triangle of
  /// the plane that holds it best (largest least weight) gives the weights.
  /// Returns the face whose weights were used.
  const Face& witnesses(Vector3r& pa, Vector3r& pb) const {
    const Face& best = faces_[best_];
    const Vector3r p = best.d * best.m;
    int chosen = best_;
    Real l[3];
    Real worst = weights(best, p, l);
    for (int f = 0; f < nf_ && worst < 0; ++f) {
      const Face& F = faces_[f];
      if (f == best_ || std::abs(F.m.dot(p) - F.d) > tolAbs_ || F.m.dot(best.m) < Real(0.5)) continue;
      Real lf[3];
      const Real wf = weights(F, p, lf);
      if (wf > worst) {
        worst = wf;
        chosen = f;
        for (int m = 0; m < 3; ++m) l[m] = lf[m];
      }
    }
    Real sum = 0;
    for (Real& x : l) {
      if (!(x > 0)) x = 0;
      sum += x;
    }
    if (!(sum > 0)) {
      l[0] = l[1] = l[2] = 1;
      sum = 3;
    }
    const Face& f = faces_[chosen];
    pa = Vector3r::Zero();
    pb = Vector3r::Zero();
    for (int m = 0; m < 3; ++m) {
      pa += (l[m] / sum) * pa_[f.v[m]];
      pb += (l[m] / sum) * pb_[f.v[m]];
    }
    return f;
  }
  const Vector3r& pa(int i) const { return pa_[i]; }
  const Vector3r& pb(int i) const { return pb_[i]; }
  /// The least support value seen, its direction (outward from D) and support pair: the
  /// overlap along that direction, an upper bound of the penetration.
  Real upperBound() const { return upperH_; }
  const Vector3r& upperDirection() const { return upperM_; }
  const Vertex& upperSupport() const { return upperS_; }
  bool hasHintNormal() const { return hasHint_; }
  const Vector3r& hintNormal() const { return hint_; }

 private:
  const PlacedShape& a_;
  const PlacedShape& b_;
  int& h1_;
  int& h2_;
  Real tolAbs_;

  Vector3r w_[kMaxVerts], pa_[kMaxVerts], pb_[kMaxVerts];
  int nv_ = 0;
  /// The first nLocal_ vertices came from a cache (resume): their points in the bodies' frames.
  Vector3r loc1_[kMaxVerts - 8], loc2_[kMaxVerts - 8];
  int nLocal_ = 0;
  bool resumed_ = false;  ///< resume() placed the polytope
  Face faces_[kMaxFaces];
  int nf_ = 0;
  int best_ = -1;
  Vector3r interior_ = Vector3r::Zero();
  Vector3r hint_ = Vector3r::Zero();
  bool hasHint_ = false;
  Real upperH_ = kInf;
  Vector3r upperM_ = Vector3r::Zero();
  Vertex upperS_{Vector3r::Zero(), Vector3r::Zero(), Vector3r::Zero()};
  /// expand's scratch, all clear between its calls: a bit per directed edge (from, to), and
  /// the horizon edge that starts at each vertex (-1: none).
  std::uint64_t edgeBits_[kMaxVerts][kEdgeWords] = {};
  int startOf_[kMaxVerts];

  void markEdge(int from, int to, bool on) {
    const std::uint64_t bit = std::uint64_t{1} << (to & 63);
    if (on)
      edgeBits_[from][to >> 6] |= bit;
    else
      edgeBits_[from][to >> 6] &= ~bit;
  }
  bool edgeMarked(int from, int to) const { return (edgeBits_[from][to >> 6] >> (to & 63)) & 1U; }

  /// Barycentric weights of p (in the face's plane) by signed areas, normalised; returns
  /// the least (negative: p lies outside the triangle).
  Real weights(const Face& f, const Vector3r& p, Real* l) const {
    const Vector3r& x0 = w_[f.v[0]];
    const Vector3r& x1 = w_[f.v[1]];
    const Vector3r& x2 = w_[f.v[2]];
    l[0] = (x1 - p).cross(x2 - p).dot(f.m);
    l[1] = (x2 - p).cross(x0 - p).dot(f.m);
    l[2] = (x0 - p).cross(x1 - p).dot(f.m);
    const Real sum = l[0] + l[1] + l[2];
    if (!(sum > 0)) return -kInf;
    for (int m = 0; m < 3; ++m) l[m] /= sum;
    return std::min(l[0], std::min(l[1], l[2]));
  }

  void addVertex(const Vertex& s) {
    w_[nv_] = s.w;
    pa_[nv_] = s.pa;
    pb_[nv_] = s.pb;
    ++nv_;
  }
  void setVertex(int i, const Vertex& s) {
    w_[i] = s.w;
    pa_[i] = s.pa;
    pb_[i] = s.pb;
  }

  // A lone point or segment grows by the support point farthest from it among a few fixed
  // directions; a triangle by the support along its normal on the origin's side. Support
  // points closer than the tolerance to the hull so far mean D is flat there.
  bool growToTetrahedron(int& iterations) {
    if (nv_ == 1) {
      static constexpr Real kAxes[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      Vertex best{w_[0], pa_[0], pb_[0]};
      Real bestDist = -1;
      for (const auto& ax : kAxes) {
        const Vertex s = supportD(a_, b_, Vector3r(ax[0], ax[1], ax[2]), h1_, h2_);
        ++iterations;
        const Real dist = (s.w - w_[0]).norm();
        if (dist > bestDist) {
          bestDist = dist;
          best = s;
        }
      }
      if (!(bestDist > tolAbs_)) return false;
      addVertex(best);
    }
    if (nv_ == 2) {
      const Vector3r e = w_[1] - w_[0];
      const Real len = e.norm();
      if (!(len > tolAbs_)) return false;
      int k = 0;
      e.cwiseAbs().minCoeff(&k);
      const Vector3r u = e.cross(Vector3r::Unit(k)).normalized();
      const Vector3r t = e.cross(u) / len;
      const Vector3r dirs[4] = {u, -u, t, -t};
      Vertex best{w_[0], pa_[0], pb_[0]};
      Real bestDist = -1;
      for (const Vector3r& d : dirs) {
        const Vertex s = supportD(a_, b_, d, h1_, h2_);
        ++iterations;
        const Real dist = (s.w - w_[0]).cross(e).norm() / len;
        if (dist > bestDist) {
          bestDist = dist;
          best = s;
        }
      }
      if (!(bestDist > tolAbs_)) {
        hint_ = u;
        hasHint_ = true;
        return false;
      }
      addVertex(best);
    }
    if (nv_ == 3) {
      Vector3r n = (w_[1] - w_[0]).cross(w_[2] - w_[0]);
      const Real nl = n.norm();
      if (!(nl > 0)) {
        // collinear: keep the longest edge and grow it again
        const Real l01 = (w_[1] - w_[0]).squaredNorm(), l02 = (w_[2] - w_[0]).squaredNorm(),
                   l12 = (w_[2] - w_[1]).squaredNorm();
        if (l02 > l01 && l02 >= l12) setVertex(1, Vertex{w_[2], pa_[2], pb_[2]});
        if (l12 > l01 && l12 > l02) setVertex(0, Vertex{w_[2], pa_[2], pb_[2]});
        nv_ = 2;
        return growToTetrahedron(iterations);
      }
      n /= nl;
      hint_ = n;
      hasHint_ = true;
      const Real side = -n.dot(w_[0]);  // the origin's offset from the plane along n
      const Vertex sp = supportD(a_, b_, n, h1_, h2_);
      const Vertex sm = supportD(a_, b_, -n, h1_, h2_);
      iterations += 2;
      const Real hp = n.dot(sp.w - w_[0]), hm = -n.dot(sm.w - w_[0]);
      bool plus = side > 0 ? true : (side < 0 ? false : hp >= hm);
      if (!((plus ? hp : hm) > tolAbs_)) plus = !plus;
      if (!((plus ? hp : hm) > tolAbs_)) return false;
      addVertex(plus ? sp : sm);
    }
    return true;
  }

  bool makeFace(int i, int j, int k, Face& f) const {
    f.v[0] = i;
    f.v[1] = j;
    f.v[2] = k;
    f.m = (w_[j] - w_[i]).cross(w_[k] - w_[i]);
    const Real len = f.m.norm();
    if (!(len > 0)) return false;
    f.m /= len;
    f.d = f.m.dot(w_[i] + w_[j] + w_[k]) / 3;
    // A face whose normal does not point away from the interior means the expansion went
    // non-convex (numerically): refuse it.
    return f.m.dot(w_[i] - interior_) > 0;
  }

  bool initialFaces() {
    if (volume6(w_[0], w_[1], w_[2], w_[3]) < 0) {
      const Vertex t{w_[1], pa_[1], pb_[1]};
      setVertex(1, Vertex{w_[2], pa_[2], pb_[2]});
      setVertex(2, t);
    }
    interior_ = (w_[0] + w_[1] + w_[2] + w_[3]) / 4;
    static constexpr int kFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    nf_ = 0;
    for (const auto& t : kFaces) {
      if (!makeFace(t[0], t[1], t[2], faces_[nf_])) return false;
      ++nf_;
    }
    return true;
  }

  int closestFace() const {
    int best = -1;
    Real bestD = kInf;
    for (int f = 0; f < nf_; ++f) {
      if (faces_[f].d < bestD) {
        bestD = faces_[f].d;
        best = f;
      }
    }
    return best;
  }

  // Remove the faces the new point sees (lies above, or less than `below` under), close the
  // hole with a fan from the horizon. The step is checked before it is committed: the horizon
  // must be one simple loop and every new face well formed (with originInside, also with the
  // origin strictly inside it); otherwise the polytope stays as it was (Stuck).
  bool expand(const Vertex& s, Real below, bool originInside) {
    if (nv_ >= kMaxVerts) return false;
    bool visible[kMaxFaces];
    int from[kMaxEdges], to[kMaxEdges];
    int ne = 0, nVisible = 0;
    for (int f = 0; f < nf_; ++f) {
      const Face& F = faces_[f];
      // A face the new point lies on to within a hundredth of the tolerance counts as seen:
      // round cores give nearly coplanar faces, and keeping one of them whose plane the point
      // is a rounding error below leaves a slightly reflex edge; such edges made the seen
      // region pinch or split (the horizon not one loop: Stuck) in 8 % of the overlapping
      // cylinder/cone pairs of gjk's GjkCgalTest. Replacing the face instead moves the
      // surface by less than that hundredth.
      visible[f] = f == best_ || F.m.dot(s.w - w_[F.v[0]]) > -below;
      if (!visible[f]) continue;
      ++nVisible;
      for (int e = 0; e < 3; ++e) {
        from[ne] = F.v[e];
        to[ne] = F.v[(e + 1) % 3];
        ++ne;
      }
    }
    // An edge of a seen face is on the horizon unless its reverse belongs to a seen face too:
    // one mark per directed edge (from, to) in a bit table, set and cleared here, instead of
    // comparing every pair of edges (that quadratic scan was a third of a resumed search).
    for (int e = 0; e < ne; ++e) markEdge(from[e], to[e], true);
    int hFrom[kMaxVerts], hTo[kMaxVerts];
    int nh = 0;
    bool tooLong = false;
    for (int e = 0; e < ne; ++e) {
      if (edgeMarked(to[e], from[e])) continue;
      if (nh >= kMaxVerts) {
        tooLong = true;
        break;
      }
      hFrom[nh] = from[e];
      hTo[nh] = to[e];
      ++nh;
    }
    for (int e = 0; e < ne; ++e) markEdge(from[e], to[e], false);
    if (tooLong || nh < 3) return false;
    // one simple loop: every start vertex used once, and following the edges from the first
    // comes back after nh steps (startOf_ is -1 outside this block)
    bool simple = true;
    for (int e = 0; e < nh && simple; ++e) {
      if (startOf_[hFrom[e]] >= 0)
        simple = false;
      else
        startOf_[hFrom[e]] = e;
    }
    int steps = 0;
    if (simple) {
      int cur = 0;
      do {
        const int next = startOf_[hTo[cur]];
        if (next < 0) {
          simple = false;
          break;
        }
        cur = next;
        ++steps;
      } while (cur != 0 && steps <= nh);
    }
    for (int e = 0; e < nh; ++e) startOf_[hFrom[e]] = -1;
    if (!simple || steps != nh) return false;
    if (nf_ - nVisible + nh > kMaxFaces) return false;

    const int iv = nv_;
    addVertex(s);
    Face fresh[kMaxVerts];
    for (int e = 0; e < nh; ++e) {
      if (!makeFace(hFrom[e], hTo[e], iv, fresh[e]) || (originInside && !(fresh[e].d > tolAbs_))) {
        --nv_;
        return false;
      }
    }
    // The faces before the first seen one stay where they are.
    int k = 0;
    while (!visible[k]) ++k;
    for (int f = k + 1; f < nf_; ++f)
      if (!visible[f]) faces_[k++] = faces_[f];
    for (int e = 0; e < nh; ++e) faces_[k++] = fresh[e];
    nf_ = k;
    return true;
  }
};

/// The answer when EPA cannot build or expand a polytope: among a few directions (both
/// senses), the one along which the cores overlap least by their support values; the overlap
/// along it is real, so the contact is sound.
void supportFallback(const PlacedShape& a, const PlacedShape& b, const Vector3r* candidates, int nc, int& h1, int& h2,
                     int& iterations, Result& res) {
  const Vector3r centre = b.pos - a.pos;
  Real bestPen = kInf;
  Vector3r bestN = Vector3r::UnitX();
  Real bestT0 = 0, bestT1 = 0;
  for (int c = 0; c < nc; ++c) {
    const Real len = candidates[c].norm();
    if (!(len > 0) || !std::isfinite(len)) continue;
    for (int sense = 0; sense < 2; ++sense) {
      const Vector3r n = (sense == 0 ? candidates[c] : Vector3r(-candidates[c])) / len;
      const Real t0 = n.dot(a.support(n, h1));   // body 1 reaches this far along n
      const Real t1 = n.dot(b.support(-n, h2));  // body 2 starts here
      ++iterations;
      const Real pen = t0 - t1;
      // ties go to the sense that points from body 1 to body 2
      if (pen < bestPen || (pen == bestPen && n.dot(centre) > bestN.dot(centre))) {
        bestPen = pen;
        bestN = n;
        bestT0 = t0;
        bestT1 = t1;
      }
    }
  }
  const Vector3r mid = (a.pos + b.pos) / 2;
  const Vector3r tangential = mid - bestN.dot(mid) * bestN;
  finish(a, b, -bestPen, bestN, tangential + bestT0 * bestN, tangential + bestT1 * bestN, res);
}

void penetration(const PlacedShape& a, const PlacedShape& b, const Simplex& S, const Vector3r& start,
                 const Tolerances& tol, Real tolAbs, int& h1, int& h2, Counters* counters, WarmStart& warm, Result& res,
                 EpaCache* store, int cacheVertices);
bool resumePenetration(const PlacedShape& a, const PlacedShape& b, const Tolerances& tol, Real tolAbs, int& h1, int& h2,
                       WarmStart& warm, Result& res, EpaCache& store, int cacheVertices);

}  // namespace

bool separatedAlong(const PlacedShape& a, const PlacedShape& b, const Vector3r& d, int& hint1, int& hint2) {
  const Real len = d.norm();
  if (!(len > 0)) return false;
  const Vector3r pb = b.support(-d, hint2);
  const Vector3r pa = a.support(d, hint1);
  return d.dot(pb - pa) > (a.margin + b.margin) * len;
}

Result contact(const PlacedShape& a, const PlacedShape& b, WarmStart& warm, const Tolerances& tol, Counters* counters,
               EpaCache* store, int cacheVertices) {
  Result res;
  const Real size = a.size > b.size ? a.size : b.size;
  const Real tolAbs = tol.relative * size;
  const Real marginSum = a.margin + b.margin;
  int h1 = warm.hint1, h2 = warm.hint2;
  if (store != nullptr && !store->empty()) {
    if (resumePenetration(a, b, tol, tolAbs, h1, h2, warm, res, *store, cacheVertices)) {
      countIf(counters, &Counters::epa);
      warm.hint1 = h1;
      warm.hint2 = h2;
      return res;
    }
    store->clear();
    res = Result{};
    h1 = warm.hint1;
    h2 = warm.hint2;
  }

  Vector3r v = warm.direction;
  if (!(v.squaredNorm() > 0) || !v.allFinite()) v = b.pos - a.pos;
  if (!(v.squaredNorm() > 0)) v = Vector3r::UnitX();
  const Vector3r start = v;

  const auto separated = [&](const Vector3r& dir, Real lowerBound, const Vertex& s) {
    const Vector3r n = dir.normalized();
    finish(a, b, lowerBound, n, s.pa, s.pb, res);
    res.touching = false;
    warm.direction = n;
    warm.simplexSize = 0;
    warm.hint1 = h1;
    warm.hint2 = h2;
    return res;
  };

  // The last simplex, moved with the bodies, and its closest point first. With
  // tol.simplexFirst the first support pair is taken along that point (along the warm
  // direction when there is none): a polytope contact whose touching features did not change
  // (a face resting on a face, however the bodies turned) has it in the plane of D's face
  // through the moved simplex, so this one pair meets the distance to rounding and ends the
  // search; the warm direction, last step's normal, meets it only if the bodies did not turn.
  // Most kept pairs that do not touch are proven apart by the first pair either way.
  Simplex S;
  Real lowerBound = -kInf;
  Real vv = kInf;
  bool overlap = false;
  {
    const int cached = warm.simplexSize < 0 ? 0 : (warm.simplexSize > 3 ? 3 : warm.simplexSize);
    for (int m = 0; m < cached; ++m) {
      // A polytope simplex often repeats a body's point (a vertex against a face, edges
      // against each other): that point is placed once (the same numbers as placing it again).
      Vertex c;
      int sameA = -1, sameB = -1;
      for (int k = 0; k < m; ++k) {
        if (warm.local1[k] == warm.local1[m]) sameA = k;
        if (warm.local2[k] == warm.local2[m]) sameB = k;
      }
      c.pa = sameA >= 0 ? S.pa[sameA] : Vector3r(a.pos + a.R * warm.local1[m]);
      c.pb = sameB >= 0 ? S.pb[sameB] : Vector3r(b.pos + b.R * warm.local2[m]);
      c.w = c.pb - c.pa;
      S.push(c, warm.local1[m], warm.local2[m]);
    }
    Vector3r dir = v;
    if (cached > 0) {
      Closest c;
      closestSimplex(S.w, S.n, c);
      S.reduceTo(c);
      vv = c.vv;
      if (tol.simplexFirst && vv > tolAbs * tolAbs && c.v.allFinite()) dir = c.v;
      v = c.v;
    }
    Vector3r la, lb;
    const Vertex s = supportLocal(a, b, -dir, h1, h2, la, lb);
    res.iterations = 1;
    lowerBound = dir.dot(s.w) / dir.norm();
    if (lowerBound > marginSum) return separated(dir, lowerBound, s);
    if (cached == 0) v = dir;
    // If the closest point meets the lower bound, the search is over; else the new point
    // joins the simplex.
    if (vv > tolAbs * tolAbs && std::sqrt(vv) - lowerBound > tolAbs) {
      S.push(s, la, lb);
      Closest c;
      closestSimplex(S.w, S.n, c);
      if (c.vv < vv) {
        S.reduceTo(c);
        v = c.v;
        vv = c.vv;
        overlap = c.n == 4;
      } else {
        --S.n;  // the new point does not help the old simplex
      }
    }
    overlap = overlap || vv <= tolAbs * tolAbs;
  }

  while (!overlap) {
    const Real vlen = std::sqrt(vv);
    if (vlen - lowerBound <= tolAbs) break;  // |v| is the distance to the tolerance
    if (res.iterations >= tol.maxGjkIterations) {
      countIf(counters, &Counters::gjkIterationLimit);
      break;
    }
    Vector3r localA, localB;
    const Vertex s = supportLocal(a, b, -v, h1, h2, localA, localB);
    ++res.iterations;
    const Real lb = v.dot(s.w) / vlen;
    if (lb > lowerBound) lowerBound = lb;
    if (lowerBound > marginSum) return separated(v, lowerBound, s);
    if (vlen - lowerBound <= tolAbs) break;
    S.push(s, localA, localB);
    Closest c;
    closestSimplex(S.w, S.n, c);
    if (c.n == 4) {
      S.reduceTo(c);
      overlap = true;
      break;
    }
    if (!(c.vv < vv)) {
      // no progress (rounding): the previous simplex is the best bound
      --S.n;
      break;
    }
    S.reduceTo(c);
    v = c.v;
    vv = c.vv;
    overlap = vv <= tolAbs * tolAbs;
  }

  if (store != nullptr) store->clear();
  if (!overlap) {
    const Real dist = std::sqrt(vv);
    Vector3r pa, pb;
    S.witnesses(pa, pb);
    finish(a, b, dist, v / dist, pa, pb, res);
    warm.direction = res.normal;
    warm.hint1 = h1;
    warm.hint2 = h2;
    warm.simplexSize = S.n;
    for (int m = 0; m < S.n; ++m) {
      warm.local1[m] = S.la[m];
      warm.local2[m] = S.lb[m];
    }
    return res;
  }

  // The cores overlap (or touch to the tolerance): penetration by EPA.
  countIf(counters, &Counters::epa);
  res.usedEpa = true;
  penetration(a, b, S, start, tol, tolAbs, h1, h2, counters, warm, res, store, cacheVertices);
  warm.hint1 = h1;
  warm.hint2 = h2;
  return res;
}

namespace {

// Out of line: the polytope's arrays stay off the stack frame of the GJK path.
[[gnu::noinline]] bool resumePenetration(const PlacedShape& a, const PlacedShape& b, const Tolerances& tol, Real tolAbs,
                                         int& h1, int& h2, WarmStart& warm, Result& res, EpaCache& store,
                                         int cacheVertices) {
  Epa epa(a, b, h1, h2, tolAbs);
  const Epa::Outcome o = epa.resume(store, tol.maxEpaIterations, res.iterations);
  // Only a converged continuation is used: anything else starts over from GJK.
  if (o != Epa::Outcome::Converged) return false;
  Vector3r pa, pb;
  const Face& carrier = epa.witnesses(pa, pb);
  // The least support overlap seen: a real overlap along a real direction, within the
  // tolerance of the polytope's bound (the nearest face's own normal can be farther off when
  // the continued polytope's nearest faces are nearly coplanar).
  const Vertex& s = epa.upperSupport();
  finish(a, b, -epa.upperBound(), -epa.upperDirection(), s.pa, s.pb, res);
  res.usedEpa = true;
  res.resumed = true;
  warm.simplexSize = 3;
  for (int m = 0; m < 3; ++m) cache(a, b, epa.pa(carrier.v[m]), epa.pb(carrier.v[m]), m, warm);
  warm.direction = res.normal;
  if (!epa.save(store, cacheVertices)) store.clear();
  return true;
}

[[gnu::noinline]] void penetration(const PlacedShape& a, const PlacedShape& b, const Simplex& S, const Vector3r& start,
                                   const Tolerances& tol, Real tolAbs, int& h1, int& h2, Counters* counters,
                                   WarmStart& warm, Result& res, EpaCache* store, int cacheVertices) {
  Epa epa(a, b, h1, h2, tolAbs);
  const Epa::Outcome out = epa.run(S, tol.maxEpaIterations, res.iterations);
  if (out == Epa::Outcome::Degenerate) {
    countIf(counters, &Counters::epaFallback);
    res.fallback = true;
    Vector3r candidates[6] = {start,           b.pos - a.pos, Vector3r::UnitX(), Vector3r::UnitY(), Vector3r::UnitZ(),
                              Vector3r::Zero()};
    int nc = 5;
    if (epa.hasHintNormal()) candidates[nc++] = epa.hintNormal();
    supportFallback(a, b, candidates, nc, h1, h2, res.iterations, res);
    warm.simplexSize = 0;
  } else {
    if (out == Epa::Outcome::Stuck) {
      countIf(counters, &Counters::epaFallback);
      res.fallback = true;
    }
    if (out == Epa::Outcome::Capped) countIf(counters, &Counters::epaIterationLimit);
    const Face& f = epa.bestFace();
    Vector3r pa, pb;
    const Face& carrier = epa.witnesses(pa, pb);
    if ((out == Epa::Outcome::Capped || (out == Epa::Outcome::Converged && tol.leastOverlap)) &&
        epa.upperBound() < kInf) {
      // Round cores refine slowly (the polytope only approximates them), and the nearest
      // face's normal may be off where its distance is close: the least support overlap
      // seen is a real overlap along a real direction, and the better normal.
      const Vertex& s = epa.upperSupport();
      finish(a, b, -epa.upperBound(), -epa.upperDirection(), s.pa, s.pb, res);
    } else {
      finish(a, b, -f.d, -f.m, pa, pb, res);
    }
    warm.simplexSize = 3;
    for (int m = 0; m < 3; ++m) cache(a, b, epa.pa(carrier.v[m]), epa.pb(carrier.v[m]), m, warm);
    if (store != nullptr && out == Epa::Outcome::Converged && !epa.save(*store, cacheVertices)) store->clear();
  }
  warm.direction = res.normal;
}

}  // namespace

}  // namespace sudodem::convex

// SPDX-License-Identifier: GPL-3.0-or-later
#include "ContactPatch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sudodem {

namespace {

constexpr int kMax = ContactPatch::kMaxVertices;

inline Real cross2(const Vector2r& a, const Vector2r& b) { return a.x() * b.y() - a.y() * b.x(); }

/// A linear function of the plane coordinates, c + g . q: a height of a flat feature, an
/// edge's inside test, the local overlap.
struct Linear {
  Real c = 0;
  Vector2r g = Vector2r::Zero();
  Real at(const Vector2r& q) const { return c + g.dot(q); }
};

/// The contact plane: coordinates q along t1, t2 and height s along n, from `origin`.
struct Frame {
  Vector3r o, n, t1, t2;
  // Any right-handed orthonormal t1, t2 will do (the patch does not depend on them): the
  // branch-free basis of Duff et al., "Building an orthonormal basis, revisited" (JCGT 6(1),
  // 2017), one division and no square root, where normalising a cross product took a square
  // root and three divisions on the path of every patch.
  Frame(const Vector3r& origin, const Vector3r& normal) : o(origin), n(normal) {
    const Real sign = std::copysign(Real(1), normal.z());
    const Real a = -1 / (sign + normal.z());
    const Real b = normal.x() * normal.y() * a;
    t1 = Vector3r(1 + sign * normal.x() * normal.x() * a, sign * b, -sign * normal.x());
    t2 = Vector3r(b, sign + normal.y() * normal.y() * a, -normal.y());
  }
};

/// The frame seen from one body: its axes in the body's own frame and the plane's origin
/// there (off = R^T (pos - o)), so that the points of a feature, given in the body's frame,
/// are projected without being placed first (two dot products a point instead of a rotation
/// and three dot products). With R the identity and pos zero, the numbers are the global ones.
struct View {
  Vector3r n, t1, t2, off;
  View(const Frame& f, const Matrix3r& R, const Vector3r& pos)
      : n(R.transpose() * f.n), t1(R.transpose() * f.t1), t2(n.cross(t1)), off(R.transpose() * (pos - f.o)) {}
  Vector2r plane(const Vector3r& x) const { return {(x + off).dot(t1), (x + off).dot(t2)}; }
  Real height(const Vector3r& x) const { return (x + off).dot(n); }
};

/// A flat face through the points p seen in the plane: its height over the plane h (the
/// plane through their mean with Newell's normal m, for four corners the cross product of the
/// diagonals, the same vector) and its corners q, counter-clockwise (the projection's
/// orientation is the sign of m . n); false when the face is not flat enough to face n.
bool flatFace(const Vector3r* p, int count, const View& f, Linear& h, Vector2r* q) {
  Vector3r mean = Vector3r::Zero();
  for (int i = 0; i < count; ++i) mean += p[i];
  Vector3r m = Vector3r::Zero();
  if (count == 4) {
    mean *= 0.25;  // = / 4 exactly, without the division
    m = (p[2] - p[0]).cross(p[3] - p[1]);
  } else {
    mean /= count;
    for (int i = 0; i < count; ++i) m += (p[i] - mean).cross(p[i + 1 == count ? 0 : i + 1] - mean);
  }
  const Real mn = m.dot(f.n);
  if (!(mn * mn > 0.25 * m.squaredNorm())) return false;
  // m . (o + q1 t1 + q2 t2 + s n - mean) = 0, solved for s.
  const Real inv = 1 / mn;
  h.c = m.dot(mean + f.off) * inv;
  h.g = Vector2r(-m.dot(f.t1) * inv, -m.dot(f.t2) * inv);
  for (int i = 0; i < count; ++i) q[i] = f.plane(p[i]);
  if (mn < 0) std::reverse(q, q + count);
  return true;
}

Real polygonArea(const Vector2r* q, int n) {
  Real a = 0;
  for (int i = 0; i < n; ++i) a += cross2(q[i], q[i + 1 == n ? 0 : i + 1]);
  return 0.5 * a;
}

/// The inside (left) of the directed edge a -> b as a linear function.
Linear leftOf(const Vector2r& a, const Vector2r& b) {
  const Vector2r d = b - a;
  Linear l;
  l.g = Vector2r(-d.y(), d.x());
  l.c = -l.g.dot(a);
  return l;
}

/// Sutherland-Hodgman: the part of the convex polygon `in` where l >= 0; -1 if it would not fit.
/// Each vertex's value of l is taken once (they are both ends of two edges). `same` is set
/// when every vertex is inside: `out` is then not written, the part being `in` itself.
int clip(const Vector2r* in, int n, const Linear& l, Vector2r* out, bool& same) {
  Real v[kMax];
  int inside = 0;
  for (int i = 0; i < n; ++i) {
    v[i] = l.at(in[i]);
    inside += v[i] >= 0;
  }
  same = inside == n;
  if (same) return n;
  if (inside == 0) return 0;
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const int j = i + 1 == n ? 0 : i + 1;
    const Real fa = v[i], fb = v[j];
    if (fa >= 0) {
      if (m == kMax) return -1;
      out[m++] = in[i];
    }
    if ((fa >= 0) != (fb >= 0)) {
      if (m == kMax) return -1;
      out[m++] = in[i] + fa / (fa - fb) * (in[j] - in[i]);
    }
  }
  return m;
}

/// The contact's energy measure E (the potential is kn E / 2; a length squared) from the
/// spring bed over the features' common area or length, E_bed = the mean of w+^2 there (a
/// uniform bed: its force is kn times the mean overlap, its moment that of the
/// overlap-weighted centroid), and the deepest overlap: while the whole common area touches
/// (`inContact` = 1, the touching share) E is the bed's; as the patch lifts off towards one
/// edge or vertex it tends to the deepest overlap squared, the energy of an edge or a vertex
/// contact, so that E does not jump where the touching feature changes (a face tilted beyond
/// the feature angle becomes its edge, an edge its vertex). Force and moment are E's
/// gradient (ContactPatch::centre), so the blend stays conservative.
Real blendedEnergy(Real bed, Real deepest, Real inContact) {
  const Real lifted = 1 - std::clamp<Real>(inContact, 0, 1);
  return bed + lifted * lifted * (deepest * deepest - bed);
}

/// The touching part of a stretch q(t) = a + t (b - a), t in [t0, t1] (an edge on a face,
/// parallel edges), whose overlap is linear in t, w(t) = w0 + t (w1 - w0), and the gradient of
/// E there with respect to a change `delta` of the overlap (linear in the plane), in closed
/// form, as PolygonGradient does for an area: the bed's (2 / L) integral of w delta over the
/// touching piece [ta, tb] (w = 0 at a cut end, so the moving cut adds nothing to it), the
/// deepest overlap's delta at the deeper end, and the touching share's, the cut's speed
/// delta / |dw/dt| over L, at the cut end.
struct StretchGradient {
  Real bed = 0, share = 0, deepest = 0, energy = 0, length = 0, slope = 0;  // length, slope: in units of t
  Real va = 0, vb = 0;  ///< the overlap at the touching piece's ends
  Vector2r pa = Vector2r::Zero(), pb = Vector2r::Zero(), deepestAt = Vector2r::Zero(), cutAt = Vector2r::Zero();
  bool cut = false;
  Real derivative(const Linear& delta) const {
    const Real lifted = 1 - share;
    const Real blend = lifted * lifted;
    const Real da = delta.at(pa), db = delta.at(pb);
    // The integral of the product of two linear functions over [ta, tb], in units of t.
    const Real dBed = share / 3 * (2 * va * da + va * db + vb * da + 2 * vb * db);
    const Real dDeepest = delta.at(deepestAt);
    const Real dShare = cut ? delta.at(cutAt) / (slope * length) : 0;
    return (1 - blend) * dBed + blend * 2 * deepest * dDeepest - 2 * lifted * dShare * (deepest * deepest - bed);
  }
};

/// The force point c of the stretch's part where w > 0 (its w-weighted centroid), the twist arm
/// and the energy's parts; false if nothing touches.
bool stretchGradient(const Vector2r& a, const Vector2r& b, Real t0, Real t1, Real w0, Real w1, StretchGradient& sg,
                     Vector2r& c, Real& twist) {
  const Real wa = w0 + t0 * (w1 - w0), wb = w0 + t1 * (w1 - w0);
  if (!(t1 > t0) || !(wa > 0 || wb > 0)) return false;
  Real ta = t0, tb = t1, va = wa, vb = wb;
  if (va < 0) ta = t0 + (t1 - t0) * wa / (wa - wb), va = 0;
  if (vb < 0) tb = t0 + (t1 - t0) * wa / (wa - wb), vb = 0;
  // A linear density on [ta, tb] has its centroid at (va + 2 vb) / (3 (va + vb)) of the way.
  const Real f = (va + 2 * vb) / (3 * (va + vb));
  c = a + (ta + f * (tb - ta)) * (b - a);
  twist = (tb - ta) * (b - a).norm() / std::sqrt(Real(12));  // r.m.s. distance from the middle
  sg.length = t1 - t0;
  sg.share = (tb - ta) / (t1 - t0);
  sg.va = va;
  sg.vb = vb;
  sg.pa = a + ta * (b - a);
  sg.pb = a + tb * (b - a);
  sg.deepest = std::max(va, vb);
  sg.deepestAt = va >= vb ? sg.pa : sg.pb;
  sg.bed = (va * va + va * vb + vb * vb) / 3 * sg.share;
  sg.energy = blendedEnergy(sg.bed, sg.deepest, sg.share);
  sg.cut = wa < 0 || wb < 0;
  sg.cutAt = wa < 0 ? sg.pa : sg.pb;
  sg.slope = std::abs(w1 - w0);
  return true;
}

/// Where two features lie on each other, seen along n: a polygon of the common area (before
/// the cut to w >= 0) or a stretch t in [t0, t1] of the segment a + t (b - a), with the local
/// overlap w, linear on it.
struct Support {
  bool polygon = false;
  int m = 0;
  Vector2r q[kMax];
  Real area = 0;
  Linear w;
  Vector2r a, b;
  Real t0 = 0, t1 = 0;
  Real wa = 0, wb = 0;  ///< the segment's overlap at a and b
};

/// The common support of the features p1 (body 1) and p2 (body 2) in the frame f; false if
/// they do not lie on each other.
bool commonSupport(const Vector3r* p1, int n1, const View& f1, const Vector3r* p2, int n2, const View& f2,
                   Real marginSum, Support& s) {
  if (n1 >= 3 && n2 >= 3) {
    // Face on face: body 1's face clipped by each edge of body 2's.
    Linear h1, h2;
    Vector2r bufA[kMax], bufB[kMax], q2[kMax];
    if (!flatFace(p1, n1, f1, h1, bufA) || !flatFace(p2, n2, f2, h2, q2)) return false;
    Vector2r* in = bufA;
    Vector2r* out = bufB;
    int m = n1;
    for (int i = 0; i < n2 && m > 0; ++i) {
      bool same = false;
      m = clip(in, m, leftOf(q2[i], q2[i + 1 == n2 ? 0 : i + 1]), out, same);
      if (m < 0) return false;
      if (!same) std::swap(in, out);
    }
    if (m < 3) return false;
    s.polygon = true;
    s.m = m;
    std::copy(in, in + m, s.q);
    s.area = polygonArea(in, m);
    s.w = Linear{marginSum - (h2.c - h1.c), -(h2.g - h1.g)};
    return s.area > 0;
  }
  s.polygon = false;
  if (n1 == 2 && n2 == 2) {
    // Parallel edges (two cylinders side by side): the common stretch of the two lines.
    const Vector2r a = f1.plane(p1[0]), b = f1.plane(p1[1]), d = f2.plane(p2[0]), e = f2.plane(p2[1]);
    const Vector2r ab = b - a, de = e - d;
    const Real lab = ab.squaredNorm(), lde = de.squaredNorm();
    if (!(lab > 0) || !(lde > 0)) return false;
    if (std::abs(cross2(ab, de)) > GJKParticle::kFeatureSin * std::sqrt(lab * lde)) return false;
    const Real td = (d - a).dot(ab) / lab, te = (e - a).dot(ab) / lab;
    s.t0 = std::max<Real>(0, std::min(td, te));
    s.t1 = std::min<Real>(1, std::max(td, te));
    // Heights along body 1's line at t = 0 and 1; body 2's at the points of its line there.
    const Real s1a = f1.height(p1[0]), s1b = f1.height(p1[1]);
    const Real sd = f2.height(p2[0]), se = f2.height(p2[1]);
    const Real ua = (a - d).dot(de) / lde, ub = (b - d).dot(de) / lde;
    const Real s2a = sd + ua * (se - sd), s2b = sd + ub * (se - sd);
    s.a = a;
    s.b = b;
    s.wa = marginSum - (s2a - s1a);
    s.wb = marginSum - (s2b - s1b);
    return s.t1 > s.t0;
  }
  // An edge on a face: the part of the edge over the face.
  const bool edge1 = n1 == 2;
  const Vector3r* edge = edge1 ? p1 : p2;
  const Vector3r* face = edge1 ? p2 : p1;
  const int nf = edge1 ? n2 : n1;
  const View& fe = edge1 ? f1 : f2;
  const View& ff = edge1 ? f2 : f1;
  Linear hf;
  Vector2r q[kMax];
  if (!flatFace(face, nf, ff, hf, q)) return false;
  const Vector2r a = fe.plane(edge[0]), b = fe.plane(edge[1]);
  Real t0 = 0, t1 = 1;
  for (int i = 0; i < nf && t0 < t1; ++i) {
    const Linear l = leftOf(q[i], q[i + 1 == nf ? 0 : i + 1]);
    const Real la = l.at(a), lb = l.at(b);
    if (la < 0 && lb < 0) return false;
    if (la < 0) t0 = std::max(t0, la / (la - lb));
    if (lb < 0) t1 = std::min(t1, la / (la - lb));
  }
  // The local core gap: body 2's height minus body 1's.
  const Real ga = edge1 ? hf.at(a) - fe.height(edge[0]) : fe.height(edge[0]) - hf.at(a);
  const Real gb = edge1 ? hf.at(b) - fe.height(edge[1]) : fe.height(edge[1]) - hf.at(b);
  s.a = a;
  s.b = b;
  s.t0 = t0;
  s.t1 = t1;
  s.wa = marginSum - ga;
  s.wb = marginSum - gb;
  return t1 > t0;
}

/// The gradient of E on a polygon support with respect to a change `delta` of the overlap
/// (linear), in closed form: the bed's (2 / A) integral of w delta over the touching part
/// (w = 0 on the cut, so the moving cut adds nothing), the deepest overlap's delta at the
/// deepest corner, and the touching share's (cut length / |grad w|) delta at the cut's middle
/// over A.
struct PolygonGradient {
  Real area = 0, mass = 0, energy = 0, bed = 0, share = 0, deepest = 0, cutLength = 0;
  Vector2r moment = Vector2r::Zero(), deepestAt = Vector2r::Zero(), cutMiddle = Vector2r::Zero();
  Real derivative(const Linear& delta) const {
    const Real lifted = 1 - share;
    const Real blend = lifted * lifted;
    const Real dBed = 2 / area * (delta.c * mass + delta.g.dot(moment));
    const Real dDeepest = delta.at(deepestAt);
    const Real dShare = cutLength > 0 ? cutLength * delta.at(cutMiddle) / area : 0;
    return (1 - blend) * dBed + blend * 2 * deepest * dDeepest - 2 * lifted * dShare * (deepest * deepest - bed);
  }
};

/// The touching part of a polygon support: integrals, share, deepest corner and cut.
bool polygonGradient(const Support& s, PolygonGradient& pg, Vector2r& c, Real& twist) {
  // The support clipped to w >= 0 with the overlap at the corners (0 on the cut), and the cut
  // itself: the first two edges of the support that change sign.
  Vector2r out[kMax], cut[2];
  Real wv[kMax], v[kMax];
  int m = 0, cuts = 0, inside = 0;
  for (int i = 0; i < s.m; ++i) {
    v[i] = s.w.at(s.q[i]);
    inside += v[i] >= 0;
  }
  // A patch that touches all over (bodies at rest) is its own touching part: no cut.
  const Vector2r* P = out;
  if (inside == s.m) {
    for (int i = 0; i < s.m; ++i) wv[i] = std::max<Real>(0, v[i]);
    m = s.m;
    P = s.q;
  } else {
    for (int i = 0; i < s.m; ++i) {
      const int j = i + 1 == s.m ? 0 : i + 1;
      const Real fa = v[i], fb = v[j];
      if (fa >= 0) {
        if (m == kMax) return false;
        wv[m] = std::max<Real>(0, fa);
        out[m++] = s.q[i];
      }
      if ((fa >= 0) != (fb >= 0)) {
        if (m == kMax) return false;
        const Vector2r x = s.q[i] + fa / (fa - fb) * (s.q[j] - s.q[i]);
        if (cuts < 2) cut[cuts++] = x;
        wv[m] = std::max<Real>(0, s.w.at(x));
        out[m++] = x;
      }
    }
  }
  if (m < 3) return false;
  int deepest = 0;
  for (int i = 1; i < m; ++i)
    if (wv[i] > wv[deepest]) deepest = i;
  // The fan's integrals with each triangle's weight 2 t = a x b, the constant factors (1/2,
  // 1/6, 1/12, 1/24) taken once at the end instead of five divisions a triangle (the compiler
  // may not turn t / 3 into a multiplication: 1/3 is not a double). The same sums up to
  // rounding.
  Real area = 0, mass = 0, square = 0, polar = 0;
  Vector2r first = Vector2r::Zero(), moment = Vector2r::Zero();
  for (int i = 1; i + 1 < m; ++i) {
    const Vector2r a = P[i] - P[0], b = P[i + 1] - P[0];
    const Real t2 = cross2(a, b);
    const Real sum = wv[0] + wv[i] + wv[i + 1];
    area += t2;
    first += t2 * (a + b);
    mass += t2 * sum;
    moment += t2 * (sum * (a + b) + wv[i] * a + wv[i + 1] * b);
    square += t2 * (wv[0] * wv[0] + wv[i] * wv[i] + wv[i + 1] * wv[i + 1] + wv[0] * wv[i] + wv[i] * wv[i + 1] +
                    wv[i + 1] * wv[0]);
    polar += t2 * (a.squaredNorm() + b.squaredNorm() + a.dot(b));
  }
  area *= 0.5;
  first /= 6;
  mass /= 6;
  moment /= 24;
  square /= 12;
  polar /= 12;
  if (!(mass > 0) || !(area > 0) || !(wv[deepest] > 0)) return false;
  c = P[0] + moment / mass;
  const Vector2r r = c - P[0];
  twist = std::sqrt(std::max<Real>(0, (polar - 2 * r.dot(first) + r.squaredNorm() * area) / area));
  pg.area = s.area;
  pg.mass = mass;
  pg.moment = moment + mass * P[0];  // about the frame's origin
  pg.share = std::clamp<Real>(area / s.area, 0, 1);
  pg.bed = square / s.area;
  pg.deepest = wv[deepest];
  pg.deepestAt = P[deepest];
  pg.energy = blendedEnergy(pg.bed, pg.deepest, pg.share);
  const Real slope = s.w.g.norm();
  if (cuts == 2 && slope > 0) {
    pg.cutLength = (cut[1] - cut[0]).norm() / slope;
    pg.cutMiddle = 0.5 * (cut[0] + cut[1]);
  }
  return true;
}

}  // namespace

Real ContactPatch::energy(const Vector3r* p1, int n1, const Vector3r* p2, int n2, const Vector3r& origin,
                          const Vector3r& n, Real marginSum) {
  constexpr Real none = std::numeric_limits<Real>::quiet_NaN();
  if (n1 < 2 || n2 < 2) return none;
  const Frame f(origin, n);
  const View v(f, Matrix3r::Identity(), Vector3r::Zero());
  Support sup;
  if (!commonSupport(p1, n1, v, p2, n2, v, marginSum, sup)) return none;
  Vector2r c;
  Real twist = 0;
  if (sup.polygon) {
    PolygonGradient pg;
    return polygonGradient(sup, pg, c, twist) ? pg.energy : none;
  }
  StretchGradient sg;
  return stretchGradient(sup.a, sup.b, sup.t0, sup.t1, sup.wa, sup.wb, sg, c, twist) ? sg.energy : none;
}

bool ContactPatch::centre(const Vector3r* p1, int n1, const Vector3r* p2, int n2, const Vector3r& origin,
                          const Vector3r& n, Real marginSum, Vector3r& centre, Real& depth, Real& twistRadius) {
  const Matrix3r I = Matrix3r::Identity();
  const Vector3r zero = Vector3r::Zero();
  return ContactPatch::centre(p1, n1, I, zero, p2, n2, I, zero, origin, n, marginSum, centre, depth, twistRadius);
}

bool ContactPatch::centre(const Vector3r* p1, int n1, const Matrix3r& R1, const Vector3r& pos1, const Vector3r* p2,
                          int n2, const Matrix3r& R2, const Vector3r& pos2, const Vector3r& origin, const Vector3r& n,
                          Real marginSum, Vector3r& centre, Real& depth, Real& twistRadius) {
  if (n1 < 2 || n2 < 2) return false;
  const Frame f(origin, n);
  Support sup;
  if (!commonSupport(p1, n1, View(f, R1, pos1), p2, n2, View(f, R2, pos2), marginSum, sup)) return false;
  Vector2r c;
  // The overlap's change per unit motion of body 2's feature: along -n, turned about t1 and
  // about t2 (see below).
  Linear along, turn1, turn2;
  along.c = -1;
  turn1.g = Vector2r(0, -1);
  turn2.g = Vector2r(1, 0);
  if (sup.polygon) {
    // Face on face: the gradient in closed form (PolygonGradient), for the same motions as a
    // stretch's below.
    PolygonGradient pg;
    if (!polygonGradient(sup, pg, c, twistRadius)) return false;
    const Real es = pg.derivative(along), e1 = pg.derivative(turn1), e2 = pg.derivative(turn2);
    Vector2r point = c;
    bool gradient = false;  // else the blended depth at the weighted centroid (its square root: only then)
    Real reach2 = 0;        // the support's farthest corner from the origin, squared
    for (int i = 0; i < sup.m; ++i) reach2 = std::max(reach2, sup.q[i].squaredNorm());
    if (es < 0) {
      const Vector2r uv(-e2 / es, e1 / es);
      if (uv.allFinite() && uv.squaredNorm() <= reach2) {
        point = uv;
        depth = -0.5 * es;
        gradient = true;
      }
    }
    if (!gradient) depth = std::sqrt(pg.energy);
    centre = f.o + point.x() * f.t1 + point.y() * f.t2;
    return true;
  }
  // The force and its point are the gradient of the potential kn E / 2 (so the contact
  // neither makes nor loses energy as bodies rock, lift off or change feature), in closed
  // form (StretchGradient): body 2's feature moved along n and turned about t1 and t2
  // through the frame's origin, which change the overlap by -1, -q.t2 and +q.t1 per unit
  // step or angle (to first order; the common support seen along n is kept). A normal force
  // kn D at the point o + u t1 + v t2 of the plane has the generalised forces kn D, kn D v
  // and -kn D u on these three motions (right-handed t1, t2, n), which fixes D = -E_s / 2,
  // u = -E_t2 / E_s and v = E_t1 / E_s.
  StretchGradient sg;
  if (!stretchGradient(sup.a, sup.b, sup.t0, sup.t1, sup.wa, sup.wb, sg, c, twistRadius)) return false;
  const Real reach = std::max(sup.a.norm(), sup.b.norm());
  const Real es = sg.derivative(along), e1 = sg.derivative(turn1), e2 = sg.derivative(turn2);
  Vector2r point = c;
  bool gradient = false;
  if (reach > 0 && es < 0) {
    const Vector2r uv(-e2 / es, e1 / es);
    // A point outside the features' reach is no gradient but a derivative at a kink.
    if (uv.allFinite() && uv.norm() <= reach) {
      point = uv;
      depth = -0.5 * es;
      gradient = true;
    }
  }
  if (!gradient) depth = std::sqrt(sg.energy);
  centre = f.o + point.x() * f.t1 + point.y() * f.t2;
  return true;
}

}  // namespace sudodem

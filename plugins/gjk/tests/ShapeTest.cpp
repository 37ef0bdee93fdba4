// SPDX-License-Identifier: GPL-3.0-or-later
// The GJK shapes: mass properties against closed forms, support mappings against dense
// surface samplings, the polyhedron's hull, principal frame and climbing, the random
// polyhedron's reproducibility, and the exact bounding box.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <vector>

#include <Eigen/Eigenvalues>

#include "Bo1_GJKParticle_Aabb.hpp"
#include "GJKCone.hpp"
#include "GJKCuboid.hpp"
#include "GJKCylinder.hpp"
#include "GJKPolyhedron.hpp"
#include "GJKSphere.hpp"
#include "VoronoiCell.hpp"
#include "sudodem/ParamError.hpp"
#include "sudodem/Registrar.hpp"
#include "sudodem/Rng.hpp"
#include "sudodem/Scene.hpp"

using namespace sudodem;
using nlohmann::json;

namespace {

constexpr Real kPi = std::numbers::pi;

json points(const std::vector<Vector3r>& v) {
  json j = json::array();
  for (const auto& x : v) j.push_back({x[0], x[1], x[2]});
  return j;
}

std::vector<Vector3r> boxVertices(const Vector3r& e) {
  std::vector<Vector3r> v;
  for (int i = 0; i < 8; ++i) v.emplace_back((i & 1) ? e[0] : -e[0], (i & 2) ? e[1] : -e[1], (i & 4) ? e[2] : -e[2]);
  return v;
}

Vector3r randomUnit(Rng& rng) {
  for (;;) {
    const Vector3r v(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Real n = v.norm();
    if (n > 0.1 && n <= 1) return v / n;
  }
}

/// Points on the surface of each core, dense enough that max d . x over them is within
/// the stated tolerance of the support value.
std::vector<Vector3r> surfaceSample(const GJKParticle& s) {
  std::vector<Vector3r> out;
  constexpr int kRim = 4000;
  auto rim = [&](Real r, Real z) {
    for (int i = 0; i < kRim; ++i) {
      const Real t = 2 * kPi * i / kRim;
      out.emplace_back(r * std::cos(t), r * std::sin(t), z);
    }
  };
  if (const auto* sp = dynamic_cast<const GJKSphere*>(&s)) {
    constexpr int kN = 20000;  // Fibonacci sphere: spacing ~ sqrt(4 pi / N) = 0.025 rad
    for (int i = 0; i < kN; ++i) {
      const Real z = 1 - (2 * i + 1.0) / kN, rho = std::sqrt(1 - z * z), phi = i * kPi * (3 - std::sqrt(5.0));
      out.push_back(sp->radius * Vector3r(rho * std::cos(phi), rho * std::sin(phi), z));
    }
  } else if (const auto* c = dynamic_cast<const GJKCone*>(&s)) {
    out.emplace_back(0, 0, 0.75 * c->height);
    rim(c->radius, -0.25 * c->height);
  } else if (const auto* y = dynamic_cast<const GJKCylinder*>(&s)) {
    rim(y->radius, 0.5 * y->height);
    rim(y->radius, -0.5 * y->height);
  } else if (const auto* b = dynamic_cast<const GJKCuboid*>(&s)) {
    out = boxVertices(b->extent);
  } else if (const auto* p = dynamic_cast<const GJKPolyhedron*>(&s)) {
    out = p->hullVertices();
  }
  return out;
}

std::vector<std::shared_ptr<GJKParticle>> allShapes() {
  return {make<GJKSphere>({{"radius", 0.7}, {"margin", 0.05}}),
          make<GJKCone>({{"radius", 0.5}, {"height", 1.6}, {"margin", 0.02}}),
          make<GJKCylinder>({{"radius", 0.4}, {"height", 1.1}, {"margin", 0.03}}),
          make<GJKCuboid>({{"extent", {0.3, 0.5, 0.9}}, {"margin", 0.01}}),
          make<GJKPolyhedron>({{"extent", {1.0, 0.6, 0.8}}, {"seed", 7}, {"margin", 0.04}})};
}

Matrix3r diag(const Vector3r& v) { return v.asDiagonal(); }

}  // namespace

// Closed forms: sphere 2/5 m r^2; cuboid m (e_y^2 + e_z^2) / 3 (half-sizes e); cylinder
// m r^2 / 2 and m (3 r^2 + h^2) / 12; cone about its centroid 3/10 m r^2 and
// 3/20 m r^2 + 3/80 m h^2 (standard tables, e.g. Meriam & Kraige). Tolerance 1e-12 relative.
TEST(GJKMass, ClosedForms) {
  const Real rho = 2500;
  {
    auto s = make<GJKSphere>({{"radius", 0.3}});
    const auto mp = s->massProperties(rho);
    const Real m = rho * 4.0 / 3.0 * kPi * 0.027;
    EXPECT_NEAR(mp.mass, m, 1e-12 * m);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(mp.inertia[k], 0.4 * m * 0.09, 1e-12 * m);
  }
  {
    auto s = make<GJKCuboid>({{"extent", {0.1, 0.2, 0.3}}});
    const auto mp = s->massProperties(rho);
    const Real m = rho * 8 * 0.1 * 0.2 * 0.3;
    EXPECT_NEAR(mp.mass, m, 1e-12 * m);
    EXPECT_NEAR(mp.inertia[0], m * (0.04 + 0.09) / 3, 1e-12 * m);
    EXPECT_NEAR(mp.inertia[1], m * (0.01 + 0.09) / 3, 1e-12 * m);
    EXPECT_NEAR(mp.inertia[2], m * (0.01 + 0.04) / 3, 1e-12 * m);
  }
  {
    auto s = make<GJKCylinder>({{"radius", 0.2}, {"height", 0.7}});
    const auto mp = s->massProperties(rho);
    const Real m = rho * kPi * 0.04 * 0.7;
    EXPECT_NEAR(mp.mass, m, 1e-12 * m);
    EXPECT_NEAR(mp.inertia[0], m * (3 * 0.04 + 0.49) / 12, 1e-12 * m);
    EXPECT_NEAR(mp.inertia[2], 0.5 * m * 0.04, 1e-12 * m);
  }
  {
    auto s = make<GJKCone>({{"radius", 0.2}, {"height", 0.7}});
    const auto mp = s->massProperties(rho);
    const Real m = rho * kPi * 0.04 * 0.7 / 3;
    EXPECT_NEAR(mp.mass, m, 1e-12 * m);
    EXPECT_NEAR(mp.inertia[0], 3.0 / 20 * m * 0.04 + 3.0 / 80 * m * 0.49, 1e-12 * m);
    EXPECT_NEAR(mp.inertia[1], mp.inertia[0], 1e-15 * m);
    EXPECT_NEAR(mp.inertia[2], 0.3 * m * 0.04, 1e-12 * m);
    EXPECT_TRUE(mp.principalFrame.isApprox(Quaternionr::Identity()));
  }
}

// The cone's and cylinder's closed forms and the cone's centroid (the local origin)
// checked independently: the hull of an inscribed N-gon pyramid / prism (N = 240) has the
// volume and moments of the round solid to O((2 pi / N)^2) = 7e-4 relative (the area
// ratio is 1 - (2 pi / N)^2 / 6, the polar moment's 1 - (2 pi / N)^2 / 3); its centroid
// is the origin to rounding when the apex is at 3h/4 and the base at -h/4.
TEST(GJKMass, ConeAndCylinderAgreeWithFinePolyhedra) {
  const Real r = 0.4, h = 1.3;
  constexpr int kN = 240;
  std::vector<Vector3r> cone{{0, 0, 0.75 * h}}, cyl;
  for (int i = 0; i < kN; ++i) {
    const Real t = 2 * kPi * i / kN;
    cone.emplace_back(r * std::cos(t), r * std::sin(t), -0.25 * h);
    cyl.emplace_back(r * std::cos(t), r * std::sin(t), -0.5 * h);
    cyl.emplace_back(r * std::cos(t), r * std::sin(t), 0.5 * h);
  }
  const Real tol = 5e-4;
  for (int which = 0; which < 2; ++which) {
    auto poly = make<GJKPolyhedron>({{"vertices", points(which == 0 ? cone : cyl)}});
    std::shared_ptr<GJKParticle> round;
    if (which == 0)
      round = make<GJKCone>({{"radius", r}, {"height", h}});
    else
      round = make<GJKCylinder>({{"radius", r}, {"height", h}});
    EXPECT_NEAR(poly->volume(), round->volume(), tol * round->volume());
    EXPECT_LT(poly->inputCentroid().norm(), 1e-12 * h);
    const Matrix3r& J = poly->inputInertia();
    const Vector3r I = round->massProperties(1).inertia;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(J(k, k), I[k], tol * I.maxCoeff()) << "which " << which << " k " << k;
    EXPECT_LT(std::abs(J(0, 1)) + std::abs(J(0, 2)) + std::abs(J(1, 2)), 1e-10 * I.maxCoeff());
  }
}

// Tonon (2004), J. Math. Stat. 1(1):8-11, worked example: tetrahedron with vertices
// (8.33220, -11.86875, 0.93355), (0.75523, 5, 16.37072), (52.61236, 5, -5.38580), (2, 5, 3),
// density 1: a = 43520.33257, b = 194711.28938, c = 191168.76173 (moments),
// a' = 4417.66150, b' = -46343.16662, c' = 11996.20119 (products, I_yz = -a', I_xz = -b',
// I_xy = -c'). The paper rounds to 1e-5 absolute; tolerance 1e-7 relative of the largest
// moment. A tetrahedron's centroid is the mean of its vertices (to rounding).
TEST(GJKMass, TononTetrahedron) {
  const std::vector<Vector3r> v{{8.33220, -11.86875, 0.93355},
                                {0.75523, 5.00000, 16.37072},
                                {52.61236, 5.00000, -5.38580},
                                {2.00000, 5.00000, 3.00000}};
  auto p = make<GJKPolyhedron>({{"vertices", points(v)}});
  const Matrix3r& J = p->inputInertia();
  const Real tol = 1e-7 * 194711.28938;
  EXPECT_NEAR(J(0, 0), 43520.33257, tol);
  EXPECT_NEAR(J(1, 1), 194711.28938, tol);
  EXPECT_NEAR(J(2, 2), 191168.76173, tol);
  EXPECT_NEAR(J(1, 2), -4417.66150, tol);
  EXPECT_NEAR(J(0, 2), 46343.16662, tol);
  EXPECT_NEAR(J(0, 1), -11996.20119, tol);
  EXPECT_NEAR((p->inputCentroid() - (v[0] + v[1] + v[2] + v[3]) / 4).norm(), 0, 1e-12 * 50);
  // Principal moments: the eigenvalues of that tensor (its trace and determinant kept).
  const Vector3r I = p->massProperties(1).inertia;
  EXPECT_NEAR(I.sum(), J.trace(), 1e-9 * J.trace());
  EXPECT_NEAR(I.prod(), J.determinant(), 1e-9 * std::abs(J.determinant()));
}

// A cube given by its 8 vertices is the cuboid: same volume, moments, identity frame.
TEST(GJKMass, PolyhedronCubeIsCuboid) {
  const Vector3r e(0.25, 0.25, 0.25);
  auto p = make<GJKPolyhedron>({{"vertices", points(boxVertices(e))}, {"margin", 0.01}});
  auto c = make<GJKCuboid>({{"extent", {e[0], e[1], e[2]}}});
  const auto mp = p->massProperties(1000), mc = c->massProperties(1000);
  EXPECT_NEAR(mp.mass, mc.mass, 1e-12 * mc.mass);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mp.inertia[k], mc.inertia[k], 1e-12 * mc.inertia[k]);
  EXPECT_TRUE(mp.principalFrame.isApprox(Quaternionr::Identity(), 1e-15));
  EXPECT_EQ(p->hullVertices().size(), 8u);
  EXPECT_EQ(p->facets().size(), 6u);  // 12 triangles, 6 planes
  EXPECT_NEAR(p->inscribedRadius(), 0.25, 1e-15);
  EXPECT_NEAR(p->coreBoundingRadius(), e.norm(), 1e-15);
  EXPECT_NEAR(p->boundingRadius(), e.norm() + 0.01, 1e-15);
  // Each vertex has 3 edges of the cube plus the diagonals of the triangulated faces.
  for (int i = 0; i < 8; ++i) EXPECT_GE(p->neighboursOf(i).size(), 3u);
}

// An elongated box (half-sizes 0.6, 0.3, 0.1), turned by q and moved by t, with points
// inside it: its principal moments are the eigenvalues of the reference tensor
// R diag(I_box) R^T (distinct, so the frame is unique up to signs), the stored vertices
// are in the principal frame, and principalFrame maps them back onto the input vertices.
// Tolerance 1e-12 relative (rounding).
TEST(GJKMass, RotatedElongatedPolyhedron) {
  const Vector3r e(0.6, 0.3, 0.1), t(1.5, -2.0, 0.25);
  const Quaternionr q = Quaternionr(AngleAxisr(0.7, Vector3r(1, 2, 3).normalized())).normalized();
  const Matrix3r R = q.toRotationMatrix();
  std::vector<Vector3r> v;
  for (const auto& x : boxVertices(e)) v.push_back(R * x + t);
  v.push_back(t);                                // interior: dropped
  v.push_back(R * Vector3r(0.6, 0.0, 0.0) + t);  // on a face: not a vertex
  auto p = make<GJKPolyhedron>({{"vertices", points(v)}});
  EXPECT_EQ(p->hullVertices().size(), 8u);

  const Real m = 8 * e.prod();
  const Vector3r Ibox =
      m / 3 * Vector3r(e[1] * e[1] + e[2] * e[2], e[0] * e[0] + e[2] * e[2], e[0] * e[0] + e[1] * e[1]);
  const Matrix3r Jref = R * diag(Ibox) * R.transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix3r> eig(Jref);
  const auto mp = p->massProperties(1);
  EXPECT_NEAR(mp.mass, m, 1e-12 * m);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mp.inertia[k], eig.eigenvalues()[k], 1e-12 * Ibox.maxCoeff());
  EXPECT_NEAR((p->inputCentroid() - t).norm(), 0, 1e-12);
  const Matrix3r Q = mp.principalFrame.toRotationMatrix();
  EXPECT_NEAR(Q.determinant(), 1, 1e-12);
  const Matrix3r D = Q.transpose() * Jref * Q;
  EXPECT_LT((D - diag(mp.inertia)).norm(), 1e-12 * Ibox.maxCoeff());
  // Every stored vertex maps back to an input vertex, and every box corner is hit.
  std::vector<bool> hit(8, false);
  for (const auto& x : p->hullVertices()) {
    const Vector3r back = Q * x + p->inputCentroid();
    int found = -1;
    for (int i = 0; i < 8; ++i)
      if ((back - v[static_cast<std::size_t>(i)]).norm() < 1e-12) found = i;
    ASSERT_GE(found, 0);
    hit[static_cast<std::size_t>(found)] = true;
  }
  EXPECT_TRUE(std::all_of(hit.begin(), hit.end(), [](bool b) { return b; }));
  // The first input point is vertex 0 (hull vertices follow the input order).
  EXPECT_LT((Q * p->hullVertices()[0] + p->inputCentroid() - v[0]).norm(), 1e-12);
}

// Degenerate input is refused with a ParamError naming the parameter.
TEST(GJKParams, InvalidInputIsRefused) {
  auto pointerOf = [](auto&& f) {
    try {
      f();
    } catch (const ParamError& e) {
      return e.pointer();
    }
    return std::string("(no error)");
  };
  const std::vector<Vector3r> flat{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 0}};
  EXPECT_EQ(pointerOf([&] { make<GJKPolyhedron>({{"vertices", points(flat)}}); }), "/vertices");
  EXPECT_EQ(pointerOf([&] {
              make<GJKPolyhedron>({{"vertices", points({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})}});
            }),
            "/vertices");
  EXPECT_EQ(pointerOf([&] { make<GJKPolyhedron>({{"vertices", json::array({{0, 0}})}}); }), "/vertices/0");
  EXPECT_EQ(pointerOf([&] { make<GJKPolyhedron>(); }), "/extent");  // random needs an extent
  EXPECT_EQ(pointerOf([&] { make<GJKSphere>({{"radius", 0.0}}); }), "/radius");
  EXPECT_EQ(pointerOf([&] { make<GJKSphere>({{"radius", 1.0}, {"margin", -0.1}}); }), "/margin");
  EXPECT_EQ(pointerOf([&] { make<GJKCone>({{"radius", 1.0}, {"height", -1.0}}); }), "/height");
  EXPECT_EQ(pointerOf([&] { make<GJKCylinder>({{"radius", -1.0}, {"height", 1.0}}); }), "/radius");
  EXPECT_EQ(pointerOf([&] { make<GJKCuboid>({{"extent", {1.0, 0.0, 1.0}}}); }), "/extent/1");
}

// Support points: on the surface (insideFunction 1 to 1e-12), h = n . p, h no less than
// n . x for every surface sample, and within the sampling's resolution of their maximum
// (rims of 4000 points: r (1 - cos(pi/4000)) < 4e-7 r; the sphere's 20000 Fibonacci points,
// 0.025 rad apart: r (1 - cos 0.025) = 3e-4 r, tolerance 1e-3 r). supportPointFrom with any length agrees with
// supportPoint.
TEST(GJKSupport, MaximisesOverSurfaceSamples) {
  Rng rng(11);
  for (const auto& s : allShapes()) {
    const auto sample = surfaceSample(*s);
    const Real size = s->coreBoundingRadius();
    const Real tol = (dynamic_cast<const GJKSphere*>(s.get()) ? 1e-3 : 1e-6) * size;
    std::vector<Vector3r> dirs{Vector3r::UnitX(),  -Vector3r::UnitX(), Vector3r::UnitY(),
                               -Vector3r::UnitY(), Vector3r::UnitZ(),  -Vector3r::UnitZ()};
    for (int i = 0; i < 150; ++i) dirs.push_back(randomUnit(rng));
    for (const auto& n : dirs) {
      Real h = 0;
      Matrix3r J;
      const Vector3r p = s->supportPoint(n, h, &J);
      EXPECT_NEAR(h, n.dot(p), 1e-14 * size);
      EXPECT_NEAR(s->supportValue(n), h, 1e-14 * size);
      EXPECT_GE(s->supportBound(n), h - 1e-14 * size);
      EXPECT_NEAR(s->insideFunction(p), 1, 1e-12) << s->typeName << " n " << n.transpose();
      Real best = -1e300;
      for (const auto& x : sample) best = std::max(best, n.dot(x));
      EXPECT_GE(h, best - 1e-13 * size) << s->typeName;
      EXPECT_LE(h, best + tol) << s->typeName;
      int hint = -1;
      const Vector3r q = s->supportPointFrom(3.7 * n, hint);
      EXPECT_NEAR((q - p).norm(), 0, 1e-13 * size) << s->typeName;
      EXPECT_TRUE(J.allFinite());
    }
  }
}

// J (the derivative of the support point in n) against central differences where the
// support point is smooth (not at the cone's apex switch or the cylinder's faces switch).
TEST(GJKSupport, DerivativeMatchesFiniteDifferences) {
  Rng rng(5);
  for (const auto& s : allShapes()) {
    for (int i = 0; i < 50; ++i) {
      const Vector3r n = randomUnit(rng);
      Real h = 0;
      Matrix3r J;
      const Vector3r p = s->supportPoint(n, h, &J);
      const Real eps = 1e-6;
      Matrix3r Jfd;
      bool smooth = true;
      for (int k = 0; k < 3; ++k) {
        Vector3r a = n, b = n;
        a[k] += eps;
        b[k] -= eps;
        Real ha, hb;
        const Vector3r pa = s->supportPoint(a, ha, nullptr), pb = s->supportPoint(b, hb, nullptr);
        if ((pa - p).norm() > 1e-3 || (pb - p).norm() > 1e-3) smooth = false;  // switched branch or vertex
        Jfd.col(k) = (pa - pb) / (2 * eps);
      }
      if (!smooth) continue;
      EXPECT_LT((J - Jfd).norm(), 1e-5 * (1 + J.norm())) << s->typeName;
    }
  }
}

// Hill climbing from every vertex as the hint ends at the brute-force argmax of d . v
// (the first index on an exact tie), for generic and axis-aligned directions.
TEST(GJKSupport, ClimbingFromAnyHintFindsTheArgmax) {
  Rng rng(3);
  auto poly = make<GJKPolyhedron>({{"extent", {1.0, 1.0, 1.0}}, {"seed", 42}});
  auto cube = make<GJKPolyhedron>({{"vertices", points(boxVertices(Vector3r(1, 2, 3)))}});
  for (const auto& p : {poly, cube}) {
    const auto& v = p->hullVertices();
    std::vector<Vector3r> dirs{Vector3r::UnitX(), -Vector3r::UnitY(), Vector3r::UnitZ(), Vector3r(1, 1, 0)};
    for (int i = 0; i < 100; ++i) dirs.push_back(rng.uniform(0.1, 10) * randomUnit(rng));
    for (const auto& d : dirs) {
      int argmax = 0;
      for (std::size_t i = 1; i < v.size(); ++i)
        if (d.dot(v[i]) > d.dot(v[static_cast<std::size_t>(argmax)])) argmax = static_cast<int>(i);
      for (int start = -1; start <= static_cast<int>(v.size()); ++start) {
        int hint = start;
        const Vector3r x = p->supportPointFrom(d, hint);
        ASSERT_EQ(hint, argmax) << "start " << start << " d " << d.transpose();
        EXPECT_EQ(x, v[static_cast<std::size_t>(argmax)]);
      }
    }
  }
}

// The random polyhedron is the same for the same seed and differs between seeds; it is
// the whole Voronoi cell (every vertex of the cell is a hull vertex, and the cell holds
// its nucleus), the nuclei keep their spacing.
TEST(GJKRandom, ReproducibleFromSeed) {
  auto a = make<GJKPolyhedron>({{"extent", {0.01, 0.01, 0.01}}, {"seed", 5}});
  auto b = make<GJKPolyhedron>({{"extent", {0.01, 0.01, 0.01}}, {"seed", 5}});
  auto c = make<GJKPolyhedron>({{"extent", {0.01, 0.01, 0.01}}, {"seed", 6}});
  ASSERT_EQ(a->hullVertices().size(), b->hullVertices().size());
  for (std::size_t i = 0; i < a->hullVertices().size(); ++i) EXPECT_EQ(a->hullVertices()[i], b->hullVertices()[i]);
  EXPECT_EQ(a->volume(), b->volume());
  EXPECT_NE(a->volume(), c->volume());
  EXPECT_GE(a->hullVertices().size(), 8u);

  const auto nuclei = VoronoiCell::nuclei(5);
  EXPECT_EQ(nuclei.front(), Vector3r(5, 5, 5));
  EXPECT_GT(nuclei.size(), 50u);  // RSA at spacing 0.75 in a box of side 5 jams at ~200
  for (std::size_t i = 0; i < nuclei.size(); ++i)
    for (std::size_t j = i + 1; j < nuclei.size(); ++j) ASSERT_GE((nuclei[i] - nuclei[j]).norm(), 0.75);
  const auto cell = VoronoiCell::cell(nuclei);
  // Every cell vertex is nearest to nucleus 0 (ties on its bisector planes) and in the box.
  for (const auto& x : cell) {
    const Real d0 = (x - nuclei[0]).norm();
    for (const auto& n : nuclei) EXPECT_GE((x - n).norm(), d0 - 1e-9);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(x[k], 2.5 - 1e-9);
      EXPECT_LE(x[k], 7.5 + 1e-9);
    }
  }
  auto fromCell = make<GJKPolyhedron>({{"vertices", points(cell)}});
  EXPECT_EQ(fromCell->hullVertices().size(), cell.size());
  // extent scales the cell componentwise: volume by the product.
  auto scaled = make<GJKPolyhedron>({{"extent", {0.01, 0.02, 0.03}}, {"seed", 5}});
  EXPECT_NEAR(scaled->volume(), fromCell->volume() * 6e-6, 1e-12 * fromCell->volume() * 6e-6);
}

// The box from Bo1_GJKParticle_Aabb holds every sampled surface point of the turned core
// widened by the margin, and touches the extreme samples within the sampling's resolution
// (as in MaximisesOverSurfaceSamples).
TEST(GJKBound, AabbIsExact) {
  Rng rng(9);
  const Bo1_GJKParticle_Aabb bo1;
  for (const auto& s : allShapes()) {
    const auto sample = surfaceSample(*s);
    const Real size = s->coreBoundingRadius();
    const Real tol = (dynamic_cast<const GJKSphere*>(s.get()) ? 1e-3 : 1e-6) * size;
    for (int trial = 0; trial < 10; ++trial) {
      Scene scene;
      const Vector3r pos(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
      scene.bodies.add(s, 0, pos);
      const Quaternionr q(AngleAxisr(rng.uniform(0, 2 * kPi), randomUnit(rng)));
      scene.bodies.ori[0] = q;
      bo1.invoke(scene, 0);
      const Matrix3r R = q.toRotationMatrix();
      Vector3r lo = Vector3r::Constant(1e300), hi = Vector3r::Constant(-1e300);
      for (const auto& x : sample) {
        const Vector3r g = pos + R * x;
        lo = lo.cwiseMin(g);
        hi = hi.cwiseMax(g);
      }
      lo.array() -= s->margin;
      hi.array() += s->margin;
      for (int k = 0; k < 3; ++k) {
        EXPECT_LE(scene.bodies.aabbMin[0][k], lo[k] + 1e-12) << s->typeName;
        EXPECT_GE(scene.bodies.aabbMax[0][k], hi[k] - 1e-12) << s->typeName;
        EXPECT_GE(scene.bodies.aabbMin[0][k], lo[k] - tol) << s->typeName;
        EXPECT_LE(scene.bodies.aabbMax[0][k], hi[k] + tol) << s->typeName;
      }
    }
  }
}

// inscribedRadius: the ball of that radius about the centroid is inside (insideFunction
// <= 1 on it), and touches (some direction reaches 1 within 1e-9) for the shapes where
// it is exact; insideFunction is < 1 at the centroid and > 1 beyond the support point.
TEST(GJKSupport, InscribedBallAndInsideFunction) {
  Rng rng(21);
  for (const auto& s : allShapes()) {
    const Real r = s->inscribedRadius();
    EXPECT_GT(r, 0);
    EXPECT_LT(s->insideFunction(Vector3r::Zero()), 1);
    Real worst = 0;
    for (int i = 0; i < 2000; ++i) {
      const Vector3r u = randomUnit(rng);
      EXPECT_LE(s->insideFunction(r * u), 1 + 1e-12) << s->typeName;
      worst = std::max(worst, s->insideFunction(r * u));
      Real h;
      const Vector3r p = s->supportPoint(u, h, nullptr);
      EXPECT_GT(s->insideFunction(1.01 * p), 1) << s->typeName;
      EXPECT_LE(s->coreBoundingRadius(), s->boundingRadius());
      EXPECT_LE(p.norm(), s->coreBoundingRadius() * (1 + 1e-12));
    }
    EXPECT_GT(worst, 0.99) << s->typeName;  // the ball nearly touches the surface
  }
}

// The surfaces VTK output draws (ConvexShape::surfaceMesh): a polyhedron without a margin
// is its own faces, closed and outward, enclosing exactly its volume; with a margin, the
// rounded surface: every vertex at the margin from the core (its support point plus the
// margin along the direction), and the mesh closed.
TEST(GJKSurfaceMesh, PolyhedronFacesAndRoundedParticles) {
  auto closedVolume = [](const SurfaceMesh& m, bool& closed) {
    std::map<std::pair<int, int>, int> edges;
    Real v = 0;
    for (const auto& t : m.triangles) {
      for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
      v += m.vertices[static_cast<std::size_t>(t[0])].dot(
               m.vertices[static_cast<std::size_t>(t[1])].cross(m.vertices[static_cast<std::size_t>(t[2])])) /
           6;
    }
    closed = !edges.empty();
    for (const auto& [e, n] : edges) closed = closed && n == 1 && edges.count({e.second, e.first}) == 1;
    return v;
  };
  auto poly = make<GJKPolyhedron>({{"extent", {1.0, 0.6, 0.8}}, {"seed", 7}});
  const SurfaceMesh faces = poly->surfaceMesh(6);
  bool closed = false;
  EXPECT_NEAR(closedVolume(faces, closed), poly->volume(), 1e-9 * poly->volume());
  EXPECT_TRUE(closed);
  EXPECT_EQ(faces.vertices.size(), poly->hullVertices().size());

  auto box = make<GJKCuboid>({{"extent", {0.3, 0.2, 0.1}}, {"margin", 0.02}});
  const SurfaceMesh rounded = box->surfaceMesh(6);
  EXPECT_EQ(rounded.vertices.size(), 362u);
  for (const auto& v : rounded.vertices) {
    const Vector3r outside = (v.cwiseAbs() - box->extent).cwiseMax(0.0);  // distance to the core box
    EXPECT_NEAR(outside.norm(), 0.02, 1e-12);
  }
  closedVolume(rounded, closed);
  EXPECT_TRUE(closed);
}

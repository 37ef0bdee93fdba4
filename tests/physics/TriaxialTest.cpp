// SPDX-License-Identifier: GPL-3.0-or-later
// The triaxial plugin in whole scenes (with dem-basic, collider-sap, superquadric):
// - servo on a simple-cubic lattice of 4 x 4 x 4 frictionless spheres under 100 kPa: every
//   contact (sphere-sphere and sphere-wall) converges to the analytic overlap, and the
//   wall stress equals the contact (Love-Weber) stress at equilibrium;
// - the small sample (scenes/triaxial-small): consolidation to 100 kPa, then drained shear
//   (label slow: minutes).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "TestKernel.hpp"
#include "sudodem/Engine.hpp"

namespace sudodem::test {
namespace {

double attr(const Simulation& sim, const std::string& label, const std::string& name) {
  double v = std::nan("");
  const Engine* e = sim.scene.findEngine(label);
  EXPECT_NE(e, nullptr) << label;
  if (e != nullptr) {
    EXPECT_TRUE(e->attribute(name, v)) << label << "." << name;
  }
  return v;
}

// Lattice: spheres of radius r at spacing 2r (touching, no force), walls tangent to the
// outer spheres. All contacts have kn = E r (FrictMat: 2 E r E r / (E r + E r)).
constexpr double kR = 1e-3, kE = 4e8, kSigma = 1e5, kN = 4;

/// Analytic equilibrium. Each of the N x N columns along an axis carries F = sigma (L/N)^2,
/// where L is the current box side; N spheres in a column have N - 1 sphere-sphere and
/// 2 sphere-wall contacts, all with overlap delta = F / kn, so L = 2 N r - (N + 1) delta.
/// The fixed point delta = sigma (L/N)^2 / kn converges in a few iterations (delta << r).
double analyticOverlap() {
  const double kn = kE * kR;
  double delta = 0;
  for (int i = 0; i < 50; ++i) {
    const double L = 2 * kN * kR - (kN + 1) * delta;
    delta = kSigma * (L / kN) * (L / kN) / kn;
  }
  return delta;
}

nlohmann::json latticeScene() {
  const double L = 2 * kN * kR;
  nlohmann::json bodies = nlohmann::json::array();
  // Walls first in a scrambled order and labelled: the engine finds them by label.
  const char* names[6] = {"left", "right", "front", "back", "bottom", "top"};
  const int order[6] = {5, 2, 0, 4, 1, 3};
  for (int k : order) {
    const int axis = k / 2;
    nlohmann::json pos = {0, 0, 0};
    pos[static_cast<std::size_t>(axis)] = k % 2 == 0 ? 0.0 : L;
    bodies.push_back({{"shape", {{"type", "Wall"}, {"axis", axis}, {"sense", k % 2 == 0 ? 1 : -1}}},
                      {"pos", pos},
                      {"label", names[k]}});
  }
  bodies.push_back({{"generate", "Grid"},
                    {"counts", {kN, kN, kN}},
                    {"origin", {kR, kR, kR}},
                    {"spacing", {2 * kR, 2 * kR, 2 * kR}},
                    {"body", {{"shape", {{"type", "Sphere"}, {"radius", kR}}}}}});
  return {{"sudodem", 1},
          {"dt", 1e-6},
          {"materials",
           {{{"type", "FrictMat"}, {"young", kE}, {"poisson", 0.5}, {"frictionAngle", 0.0}, {"density", 2650}}}},
          {"bodies", bodies},
          {"engines",
           {{{"type", "ForceResetter"}},
            {{"type", "InsertionSortCollider"}, {"verletDist", 0.05 * kR}},
            {{"type", "InteractionLoop"},
             {"geometry", {"Ig2_Sphere_Sphere_ScGeom", "Ig2_Wall_Sphere_ScGeom"}},
             {"physics", {"Ip2_FrictMat_FrictMat_FrictPhys"}},
             {"laws", {"Law2_ScGeom_FrictPhys_CundallStrack"}}},
            {{"type", "CompressionEngine"},
             {"label", "triax"},
             {"walls", {"left", "right", "front", "back", "bottom", "top"}},
             {"goalx", kSigma},
             {"goaly", kSigma},
             {"goalz", kSigma},
             {"max_vel", 0.05},
             {"gain_alpha", 0.5},
             {"f_threshold", 1e-4},
             {"fmin_threshold", 1e-4},
             {"unbf_tol", 1e-4},
             {"solve_num_max", 100},
             {"iterate_num_max", 10},
             {"echo_interval", 0},
             {"savedata_interval", 0}},
            {{"type", "NewtonIntegrator"}, {"label", "newton"}, {"damping", 0.5}}}},
          {"run", {{"iterations", 200000}}}};
}

TEST(TriaxialLattice, ServoConvergesToTheAnalyticOverlapAndWallStressEqualsContactStress) {
  auto sim = loadScene(latticeScene(), "triax-lattice");
  sim->run();
  ASSERT_TRUE(sim->scene.events.count("triax.consolidated")) << "not consolidated after " << sim->scene.iter;
  const double delta = analyticOverlap();
  const double kn = kE * kR;
  std::printf("lattice: consolidated at step %lld; analytic overlap %.6e m (F = %.6g N)\n", sim->scene.iter, delta,
              kn * delta);
  int contacts = 0;
  double worst = 0;
  for (const Contact& c : sim->scene.contacts) {
    if (!c.isReal()) continue;
    ++contacts;
    worst = std::max(worst, std::abs(c.geom->penetrationDepth - delta) / delta);
  }
  // 4^3 spheres: 3 * 4^2 * 3 sphere-sphere contacts and 6 * 4^2 wall contacts.
  EXPECT_EQ(contacts, 3 * 16 * 3 + 6 * 16);
  // Tolerance 1e-3 of the overlap: the criteria stop the servo within 1e-4 of the goal
  // stress and at an unbalanced force ratio below 1e-4 (each contact force to ~1e-4).
  EXPECT_LT(worst, 1e-3) << "largest relative overlap error";
  std::printf("lattice: largest relative overlap error %.3g\n", worst);
  // Wall stress (forces on the walls / areas) against the Love-Weber contact stress: equal
  // at equilibrium up to the unbalanced force (< 1e-4), so 1e-3 relative.
  for (const char* a : {"xx", "yy", "zz"}) {
    const double wall = attr(*sim, "triax", std::string("s") + a);
    const double contact = attr(*sim, "triax", std::string("stress.") + a);
    EXPECT_NEAR(contact, wall, 1e-3 * wall) << a;
    EXPECT_NEAR(wall, kSigma, 1e-3 * kSigma) << a;
  }
  EXPECT_LT(std::abs(attr(*sim, "triax", "stress.xy")), 1e-6 * kSigma);
  // Box side from the analytic overlap.
  const double L = 2 * kN * kR - (kN + 1) * delta;
  EXPECT_NEAR(attr(*sim, "triax", "width"), L, 1e-3 * delta);
  EXPECT_NEAR(attr(*sim, "triax", "height"), L, 1e-3 * delta);
}

}  // namespace
}  // namespace sudodem::test

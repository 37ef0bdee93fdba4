// SPDX-License-Identifier: GPL-3.0-or-later
// The triaxial plugin in whole scenes (with dem-basic, collider-sap, superquadric):
// - servo on a simple-cubic lattice of 4 x 4 x 4 frictionless spheres under 100 kPa: every
//   contact (sphere-sphere and sphere-wall) converges to the analytic overlap, and the
//   wall stress equals the contact (Love-Weber) stress at equilibrium;
// - the small sample (scenes/triaxial-small): consolidation to 100 kPa, then drained shear
//   (label slow: minutes).

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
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

// ---- the small sample (scenes/triaxial-small) -------------------------------------------

struct Row {
  double strain, volStrain, p, q;
};

std::vector<Row> readData(const std::filesystem::path& file, std::string& header) {
  std::ifstream in(file);
  std::getline(in, header);
  std::vector<Row> rows;
  Row r{};
  while (in >> r.strain >> r.volStrain >> r.p >> r.q) rows.push_back(r);
  return rows;
}

/// The shear stage as the example-2 shear script sets it (a stage's `set`), applied to the
/// running engine: drained, 100 kPa confinement, ramp 10 steps in 2 chunks.
void startShear(Simulation& sim, double goalz, double target, long long savedata) {
  nlohmann::json p;
  for (const auto& e : sim.resolved["engines"]) {
    if (e.value("label", "") == "triax") p = e;
  }
  ASSERT_FALSE(p.is_null());
  p.erase("type");
  p["z_servo"] = false;
  p["goalx"] = 1e5;
  p["goaly"] = 1e5;
  p["goalz"] = goalz;
  p["ramp_interval"] = 10;
  p["ramp_chunks"] = 2;
  p["file"] = "sheardata";
  p["savedata_interval"] = savedata;
  p["target_strain"] = target;
  Engine* e = sim.scene.findEngine("triax");
  ASSERT_NE(e, nullptr);
  ASSERT_TRUE(e->applyParams(Params(p)));
  sim.scene.stopRequested = false;
}

void consolidateSmallSample(Simulation& sim) {
  const auto t0 = std::chrono::steady_clock::now();
  sim.run();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(sim.scene.events.count("triax.consolidated")) << "not consolidated after " << sim.scene.iter;
  const double p = attr(sim, "triax", "p"), q = attr(sim, "triax", "q"), u = attr(sim, "triax", "unbalanced");
  std::printf("small sample: consolidated at step %lld in %.1f s: p = %.6g Pa, q/p = %.3g, unbalanced %.3g, e = %.5g\n",
              sim.scene.iter, secs, p, q / p, u, attr(sim, "triax", "e"));
  // The engine's own criteria (f_threshold, fmin_threshold, unbf_tol of the scene = 0.01),
  // checked again from its attributes. The velocities were zeroed, the forces not changed.
  EXPECT_LT(std::abs(p - 1e5), 0.01 * 1e5);
  EXPECT_LT(q / p, 0.01);
  EXPECT_LT(u, 0.01);
}

TEST(TriaxialSmall, ConsolidatesTo100kPaThenShearCurveRisesFromZero) {
  auto sim = loadScene(readSourceScene("scenes/triaxial-small/consolidate.json"), "triax-small");
  consolidateSmallSample(*sim);
  const double p0 = attr(*sim, "triax", "p"), q0 = attr(*sim, "triax", "q");
  // A short shear (0.5 % axial strain at the scene's strain rate 2 goalz = 0.02 /s, dt 1e-4:
  // 2500 steps); the full 10 % curve is the slow test below.
  startShear(*sim, 0.01, 0.005, 125);
  sim->limit.iterations = sim->scene.iter + 10000;
  sim->run();
  sim->finish();
  ASSERT_TRUE(sim->scene.events.count("triax.targetStrainReached"));
  std::string header;
  const auto rows = readData(sim->scene.outputDir / "sheardata", header);
  EXPECT_EQ(header, "AxialStrain VolStrain meanStress deviatorStress");
  ASSERT_GE(rows.size(), 15u);
  std::printf("small sample shear: start q/p = %.3g;", q0 / p0);
  for (std::size_t i = 0; i < rows.size(); i += 4) std::printf(" [%.4f %.3g]", rows[i].strain, rows[i].q / rows[i].p);
  std::printf("\n");
  // q starts at ~0 (consolidated: q/p < 0.01) and rises above 0.12 p within 0.5 % strain.
  // How far it rises depends on the realisation of this loose 300-particle sample: with the
  // generator seeds 11245642, 1, 4 and 5 (and with the same seed but contacts summed in
  // another order, i.e. other last bits) q/p at 0.43 % strain was 0.16-0.29, so the bound
  // sits below that spread; it fails when the shear does not load the sample. Meanwhile
  // the confinement is held (drained: lateral walls servoed to 100 kPa, so p - q/3, the
  // lateral stress, stays at 1e5). 300 loose particles slip now and then: the lateral stress
  // drops by several per cent within a few hundred steps and the servo restores it, so the
  // mean over the rows is held to 3 % and every row to 10 %. Walls that did not servo (fixed)
  // would let the lateral stress grow with the axial one and fail the mean.
  EXPECT_LT(q0 / p0, 0.01);
  double peak = 0, lateralSum = 0;
  for (const auto& r : rows) {
    peak = std::max(peak, r.q / r.p);
    lateralSum += r.p - r.q / 3;
    EXPECT_NEAR(r.p - r.q / 3, 1e5, 0.10e5) << "at axial strain " << r.strain;
  }
  EXPECT_GT(peak, 0.12);
  EXPECT_GT(rows.back().q, rows.front().q);
  EXPECT_NEAR(lateralSum / static_cast<double>(rows.size()), 1e5, 0.03e5);
  EXPECT_NEAR(attr(*sim, "triax", "sxx"), 1e5, 0.10e5);
  EXPECT_GT(attr(*sim, "triax", "strain"), 0.005);
}

// Disabled in the normal suite (minutes); run by the ctest entry triaxial_small_shear_10pct (label slow).
TEST(TriaxialSmallSlow, DISABLED_ShearTo10Percent) {
  auto sim = loadScene(readSourceScene("scenes/triaxial-small/consolidate.json"), "triax-small-10");
  consolidateSmallSample(*sim);
  startShear(*sim, 0.01, 0.1, 2500);
  sim->limit.iterations = sim->scene.iter + 100000;
  const auto t0 = std::chrono::steady_clock::now();
  sim->run();
  sim->finish();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(sim->scene.events.count("triax.targetStrainReached"));
  std::string header;
  const auto rows = readData(sim->scene.outputDir / "sheardata", header);
  std::printf("small sample: sheared to 10 %% in %.1f s (%lld steps); AxialStrain VolStrain p q q/p:\n", secs,
              sim->scene.iter);
  for (const Row& r : rows) std::printf("%.4f %.5f %.0f %.0f %.3f\n", r.strain, r.volStrain, r.p, r.q, r.q / r.p);
  ASSERT_GE(rows.size(), 10u);
  double peak = 0;
  for (const Row& r : rows) peak = std::max(peak, r.q / r.p);
  EXPECT_GT(peak, 0.3);
  EXPECT_LT(rows.front().q / rows.front().p, peak);
}

}  // namespace
}  // namespace sudodem::test

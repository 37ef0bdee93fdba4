// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <string>
#include <vector>

#include "BoxWalls.hpp"
#include "sudodem/Engine.hpp"
#include "sudodem/OutputFile.hpp"

namespace sudodem::triaxial {

/// SudoDEM's servo-controlled true-triaxial engine for a cuboid specimen between six walls:
/// isotropic consolidation to a target stress (z_servo = true), then strain-controlled
/// axial compression with drained lateral servo or at constant volume (z_servo = false).
/// Walls are moved by editing their positions (SudoDEM's SOLE_GAIN servo).
class CompressionEngine : public Engine {
 public:
  static constexpr const char* kTypeName = "CompressionEngine";
  static constexpr const char* kTypeDoc =
      "SudoDEM's true-triaxial servo for a cuboid specimen between six walls: isotropic consolidation to goalx, "
      "goaly, goalz, then axial compression at strain rate 2 goalz, drained or at constant volume.";
  static void declare(Declaration<CompressionEngine>& d);

  CompressionEngine() = default;
  ~CompressionEngine() override;
  CompressionEngine(const CompressionEngine&) = delete;
  CompressionEngine& operator=(const CompressionEngine&) = delete;

  void configure() override;
  void setup(Scene& scene) override;
  void run(Scene& scene) override;
  void finish(Scene& scene) override;

  void saveState(nlohmann::json& out) const override;
  void loadState(const nlohmann::json& in) override;
  /// New parameters from a stage's `set`; switching z_servo starts a new stage, a new
  /// `file` a new data file, new `walls` are looked up again (the run state is kept).
  bool applyParams(const Params& merged) override;

  /// Speed of each of the two axial walls at ramp step `rampNum` (1-based, after SudoDEM's
  /// increment) as a multiple-of-goalz formula of §11.7: rises to about 2 goalz over the first
  /// half of the ramp, then falls back to about goalz.
  static Real rampVelocity(long long rampNum, long long rampInterval, long long rampChunks, Real goalz);
  /// Servo gain of a wall: wall displacement per pascal of stress error, alpha A / Σkn.
  static Real gain(Real alpha, Real area, Real sumKn);

  // Parameters (SudoDEM's names; see declare()).
  std::vector<std::string> walls;
  bool cubic_specimen = true;
  bool z_servo = true, continueFlag = false, hydroStrain = false, stopOnDone = true, quietOnDone = true;
  long long shearMode = 1;
  Real gain_alpha = 0.5, target_strain = 0.15, f_threshold = 0.01, fmin_threshold = 0.01, unbf_tol = 0.01;
  long long iterate_num_max = 100, solve_num_max = 2000, echo_interval = 1000, ramp_interval = 10000, ramp_chunks = 400,
            savedata_interval = 12;
  std::array<bool, 6> activated{true, true, true, true, true, true};
  Real hydroStrainRate = 0, goalx = 0, goaly = 0, goalz = 0, max_vel = 1, free_wall_step = 0.01;
  std::string file = "recordData";
  Real height0Param = 0, width0Param = 0, depth0Param = 0;

 private:
  void initialize(Scene& scene);
  void measure(const Scene& scene);
  void updateGains(const Scene& scene);
  void moveWall(Scene& scene, int k, Real outward) const;
  void servo(Scene& scene, bool withZ);
  void hydroConsolidation(Scene& scene);
  /// Smallest bounding radius of the bodies that are not the six walls (infinite if none).
  Real smallestParticleRadius(const Scene& scene) const;
  void consolidationStep(Scene& scene);
  void shearStep(Scene& scene);
  void constantVolume(Scene& scene);
  void consolidationDone(Scene& scene, Real p, Real q, Real u);
  void record(Scene& scene);
  void echo(const Scene& scene);
  void openDataFile(const Scene& scene);
  void closeDataFile();
  std::string event(const char* what) const;
  /// Love–Weber sum of the current step (cached per step: recorders read it too).
  const Matrix3r& stressSum() const;
  Real boxVolume() const { return size_.x() * size_.y() * size_.z(); }
  Real axialStrain() const;
  Real volumetricStrain() const;
  std::pair<Real, Real> pq() const;
  Real unbalanced() const;

  const Scene* scene_ = nullptr;
  BoxWalls box_;
  bool wallsResolved_ = false;

  // Run state (checkpointed by saveState).
  bool firstRunDone_ = false;
  Vector3r ref_ = Vector3r::Zero();  ///< width0, depth0, height0
  Real initBoxVolume_ = 0, solidVolume_ = 0;
  std::uint64_t bodiesVersion_ = 0;
  std::array<Real, 6> gains_{};
  long long rampNum_ = 0, runs_ = 0;
  bool shearStarted_ = false, consolidated_ = false, targetReached_ = false;
  Real lastUnbalanced_ = 1;
  Real smallestRadius_ = 0;  ///< of the particles, for free_wall_step (0: not known yet)

  // Per-step measurements.
  Vector3r size_ = Vector3r::Zero();    ///< width, depth, height
  std::array<Real, 6> wallStress_{};    ///< compression positive, per wall
  Vector3r stress_ = Vector3r::Zero();  ///< sxx, syy, szz: averages of opposite walls

  mutable Matrix3r cachedSum_ = Matrix3r::Zero();
  mutable long long cachedIter_ = -1;
  mutable std::uint64_t cachedVersion_ = 0;
  mutable Real cachedUnbalanced_ = 0;
  mutable long long cachedUnbalancedIter_ = -1;

  OutputFile out_{"CompressionEngine"};
  std::string resumePath_;  ///< from loadState: the file to continue and its length then
  long long resumeBytes_ = -1;
};

}  // namespace sudodem::triaxial

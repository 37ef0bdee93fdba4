// SPDX-License-Identifier: GPL-3.0-or-later
#include "ObservablesRecorder.hpp"

#include <cmath>

namespace sudodem {

namespace {

nlohmann::json vec(const Vector3r& v) { return nlohmann::json::array({v[0], v[1], v[2]}); }

}  // namespace

ObservablesRecorder::ObservablesRecorder(long long period) : period_(period < 1 ? 1 : period) {
  typeName = "ObservablesRecorder";
}

void ObservablesRecorder::run(Scene& scene) {
  // scene.iter is the index of the step being executed: after it, iter + 1 steps are done.
  const long long done = scene.iter + 1;
  if (done % period_ != 0) return;
  nlohmann::json s = sample(scene);
  s["step"] = done;
  s["time"] = scene.time + scene.dt;
  samples_.push_back(std::move(s));
  lastSampled_ = done;
}

void ObservablesRecorder::finish(Scene& scene) {
  // The final state is always compared, whatever the period.
  if (scene.iter == lastSampled_ || scene.iter == 0) return;
  nlohmann::json s = sample(scene);
  s["step"] = scene.iter;
  s["time"] = scene.time;
  samples_.push_back(std::move(s));
  lastSampled_ = scene.iter;
}

nlohmann::json ObservablesRecorder::sample(const Scene& scene) {
  const BodyStore& b = scene.bodies;
  const std::size_t n = b.size();
  nlohmann::json pos = nlohmann::json::array(), ori = nlohmann::json::array(), vel = nlohmann::json::array(),
                 angVel = nlohmann::json::array(), force = nlohmann::json::array(), torque = nlohmann::json::array();
  Real kinetic = 0, solidVolume = 0;
  for (std::size_t i = 0; i < n; ++i) {
    pos.push_back(vec(b.pos[i]));
    const Quaternionr& q = b.ori[i];
    ori.push_back({q.w(), q.x(), q.y(), q.z()});
    vel.push_back(vec(b.vel[i]));
    angVel.push_back(vec(b.angVel[i]));
    force.push_back(vec(b.force[i]));
    torque.push_back(vec(b.torque[i]));
    // Rotational energy in the principal frame, where the inertia is diagonal.
    const Vector3r wLocal = q.conjugate() * b.angVel[i];
    kinetic += 0.5 * b.mass[i] * b.vel[i].squaredNorm() + 0.5 * wLocal.dot(b.inertia[i].cwiseProduct(wLocal));
    if (!b.isFixed(static_cast<BodyId>(i))) {
      const Real v = b.shape[i]->volume();
      if (std::isfinite(v)) solidVolume += v;
    }
  }
  // Love-Weber sum over real contacts, each body's branch vector from its centre to the
  // contact point; fixed bodies (walls) have no meaningful centre and are left out.
  // Divided by the solid volume of the free bodies: a scale that needs no notion of the
  // sample's box, so that the number is well defined for any scene.
  Matrix3r stress = Matrix3r::Zero();
  std::size_t real = 0;
  for (const Contact& c : scene.contacts) {
    if (!c.isReal()) continue;
    ++real;
    const Vector3r f1 = c.phys->force;
    const Vector3r& xc = c.geom->contactPoint;
    const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
    if (!b.isFixed(c.id1)) stress += f1 * (xc - b.pos[i1]).transpose();
    if (!b.isFixed(c.id2)) stress += (-f1) * (xc - b.pos[i2]).transpose();
  }
  if (solidVolume > 0) stress /= solidVolume;
  nlohmann::json st = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) st.push_back(stress(r, k));
  }
  return {{"bodies", n},      {"pos", pos},       {"ori", ori},
          {"vel", vel},       {"angVel", angVel}, {"force", force},
          {"torque", torque}, {"contacts", real}, {"kineticEnergy", kinetic},
          {"stress", st}};
}

nlohmann::json ObservablesRecorder::document() const {
  return {{"fields",
           {{"pos", "body positions [m]"},
            {"ori", "body orientations, quaternion w x y z (q and -q are the same rotation)"},
            {"vel", "body velocities [m/s]"},
            {"angVel", "body angular velocities [rad/s]"},
            {"force", "contact force on each body, gravity excluded [N]"},
            {"torque", "contact torque on each body [N m]"},
            {"contacts", "number of real contacts"},
            {"kineticEnergy", "translational plus rotational kinetic energy [J]"},
            {"stress",
             "sum over contacts of f (x) (x_contact - x_body) of free bodies / their solid volume, "
             "row-major 3x3 [Pa]"}}},
          {"samples", samples_}};
}

}  // namespace sudodem

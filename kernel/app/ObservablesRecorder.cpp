// SPDX-License-Identifier: GPL-3.0-or-later
#include "ObservablesRecorder.hpp"

#include <cmath>

namespace sudodem {

namespace {

void append(std::vector<double>& out, const Vector3r& v) { out.insert(out.end(), {v[0], v[1], v[2]}); }

/// Fills `s` from the scene, reusing its buffers (a sample per step must not allocate).
void fill(const Scene& scene, ObservableSample& s) {
  const BodyStore& b = scene.bodies;
  const std::size_t n = b.size();
  for (auto* v : {&s.pos, &s.vel, &s.angVel, &s.force, &s.torque}) {
    v->clear();
    v->reserve(3 * n);
  }
  s.ori.clear();
  s.ori.reserve(4 * n);
  Real kinetic = 0, solidVolume = 0;
  for (std::size_t i = 0; i < n; ++i) {
    append(s.pos, b.pos[i]);
    const Quaternionr& q = b.ori[i];
    s.ori.insert(s.ori.end(), {q.w(), q.x(), q.y(), q.z()});
    append(s.vel, b.vel[i]);
    append(s.angVel, b.angVel[i]);
    append(s.force, b.force[i]);
    append(s.torque, b.torque[i]);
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
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) s.stress[static_cast<std::size_t>(3 * r + k)] = stress(r, k);
  }
  s.contacts = static_cast<double>(real);
  s.kineticEnergy = kinetic;
}

}  // namespace

ObservablesRecorder::ObservablesRecorder(long long period, Sink sink)
    : period_(period < 1 ? 1 : period), sink_(std::move(sink)) {
  typeName = "ObservablesRecorder";
}

void ObservablesRecorder::run(Scene& scene) {
  // scene.iter is the index of the step being executed: after it, iter + 1 steps are done.
  const long long done = scene.iter + 1;
  if (done % period_ != 0) return;
  fill(scene, scratch_);
  scratch_.step = done;
  scratch_.time = scene.time + scene.dt;
  sink_(scratch_);
  lastSampled_ = done;
}

void ObservablesRecorder::finish(Scene& scene) {
  // The final state is always compared, whatever the period.
  if (scene.iter == lastSampled_ || scene.iter == 0) return;
  fill(scene, scratch_);
  scratch_.step = scene.iter;
  scratch_.time = scene.time;
  sink_(scratch_);
  lastSampled_ = scene.iter;
}

ObservableSample ObservablesRecorder::capture(const Scene& scene) {
  ObservableSample s;
  fill(scene, s);
  return s;
}

nlohmann::json ObservablesRecorder::sample(const Scene& scene) {
  nlohmann::json j = capture(scene).toJson();
  j.erase("step");
  j.erase("time");
  return j;
}

nlohmann::json ObservablesRecorder::fieldDescriptions() {
  return {{"pos", "body positions [m]"},
          {"ori", "body orientations, quaternion w x y z (q and -q are the same rotation)"},
          {"vel", "body velocities [m/s]"},
          {"angVel", "body angular velocities [rad/s]"},
          {"force", "contact force on each body, gravity excluded [N]"},
          {"torque", "contact torque on each body [N m]"},
          {"contacts", "number of real contacts"},
          {"kineticEnergy", "translational plus rotational kinetic energy [J]"},
          {"stress",
           "sum over contacts of f (x) (x_contact - x_body) of free bodies / their solid volume, "
           "row-major 3x3 [Pa]"}};
}

}  // namespace sudodem

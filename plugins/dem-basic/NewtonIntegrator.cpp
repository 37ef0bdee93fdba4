// SPDX-License-Identifier: GPL-3.0-or-later
#include "NewtonIntegrator.hpp"

#include "sudodem/Log.hpp"

namespace sudodem {

NewtonIntegrator::NewtonIntegrator(const Params& p)
    : Engine(p),
      damping(p.real("damping")),
      gravity(p.vector3("gravity")),
      exactAsphericalRot(p.boolean("exactAsphericalRot")) {
  if (p.integer("isSuperquadrics") != 0) {
    log::info("NewtonIntegrator: 'isSuperquadrics' is accepted for SudoDEM compatibility but not needed: "
              "every aspherical shape is integrated through its angular momentum");
  }
}

Schema NewtonIntegrator::schema() {
  Schema s = Engine::baseSchema();
  s.real("damping", 0.2, "local (non-viscous) damping ratio, applied to each acceleration component; gravity included")
      .range(0, 1);
  s.vector3("gravity", {0, 0, 0}, "gravitational acceleration").units("m/s^2");
  s.boolean("exactAsphericalRot", true,
            "integrate aspherical bodies through their angular momentum (false: as if spherical)");
  s.integer("isSuperquadrics", 0, "SudoDEM's shape-family switch; accepted and ignored (not needed here)").range(0, 4);
  return s;
}

void NewtonIntegrator::setup(Scene& scene) { scene_ = &scene; }

Real NewtonIntegrator::kineticEnergy(const Scene& scene) {
  const auto& b = scene.bodies;
  Real e = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.isFixed(static_cast<BodyId>(i))) continue;
    e += 0.5 * b.mass[i] * b.vel[i].squaredNorm();
    // Rotational energy in the principal frame: sum I_k w_k^2 / 2.
    const Vector3r wl = b.ori[i].conjugate() * b.angVel[i];
    e += 0.5 * (b.inertia[i].array() * wl.array().square()).sum();
  }
  return e;
}

bool NewtonIntegrator::attribute(std::string_view name, double& out) const {
  if (name == "kineticEnergy") {
    out = scene_ != nullptr ? kineticEnergy(*scene_) : 0.0;
    return true;
  }
  if (name == "damping") {
    out = damping;
    return true;
  }
  return false;
}

std::vector<std::string> NewtonIntegrator::attributeNames() const { return {"kineticEnergy", "damping"}; }

namespace {

/// SudoDEM's second-order local damping of one acceleration component:
/// a <- a (1 - damping sgn(a (v + a dt/2))).
inline Real damped(Real a, Real v, Real dt, Real damping) { return a * (1 - damping * sgn(a * (v + 0.5 * dt * a))); }

/// dq/dt for body-frame angular velocity w: q * (0, w) / 2.
inline Quaternionr qdot(const Vector3r& wBody, const Quaternionr& q) {
  const Quaternionr w(0, wBody.x(), wBody.y(), wBody.z());
  Quaternionr d = q * w;
  d.coeffs() *= 0.5;
  return d;
}

}  // namespace

void NewtonIntegrator::integrateBody(Scene& scene, std::size_t i) const {
  auto& b = scene.bodies;
  const Real dt = scene.dt;
  const std::uint8_t blocked = b.blockedDOFs[i];
  Vector3r& v = b.vel[i];
  Vector3r& w = b.angVel[i];
  if (blocked != DOF_ALL) {
    const Vector3r& f = b.force[i];
    const Real m = b.mass[i];
    for (int k = 0; k < 3; ++k) {
      if (blocked & (1u << k)) continue;  // velocity stays as prescribed
      const Real a = f[k] / m + gravity[k];
      v[k] += dt * damped(a, v[k], dt, damping);
    }
    const bool aspherical = exactAsphericalRot && b.aspherical[i];
    if (!aspherical) {
      const Vector3r& t = b.torque[i];
      const Vector3r& I = b.inertia[i];
      for (int k = 0; k < 3; ++k) {
        if (blocked & (1u << (k + 3))) continue;
        const Real alpha = t[k] / I[k];
        w[k] += dt * damped(alpha, w[k], dt, damping);
      }
    } else {
      // Angular-momentum leapfrog for aspherical bodies (quaternion form), with first-order
      // damping of the torque as SudoDEM applies to aspherical bodies.
      Vector3r M = b.torque[i];
      for (int k = 0; k < 3; ++k) {
        if (blocked & (1u << (k + 3))) M[k] = 0;
        else M[k] *= 1 - damping * sgn(M[k] * w[k]);
      }
      Vector3r& L = b.angMom[i];
      Quaternionr& q = b.ori[i];
      const Vector3r& I = b.inertia[i];
      const Matrix3r toLocal = q.conjugate().toRotationMatrix();
      const Vector3r Ln = L + 0.5 * dt * M;
      const Vector3r wn = (toLocal * Ln).cwiseQuotient(I);
      Quaternionr qHalf = q;
      qHalf.coeffs() += 0.5 * dt * qdot(wn, q).coeffs();
      L += dt * M;
      const Vector3r wHalf = (toLocal * L).cwiseQuotient(I);
      q.coeffs() += dt * qdot(wHalf, qHalf).coeffs();
      q.normalize();
      w = q * wHalf;
      b.pos[i] += dt * v;
      return;
    }
  }
  // Spherical rotation (also for fixed bodies turning at a prescribed angular velocity).
  const Real wn = w.norm();
  if (wn > 0) {
    b.ori[i] = AngleAxisr(wn * dt, w / wn) * b.ori[i];
    b.ori[i].normalize();
  }
  b.pos[i] += dt * v;
}

void NewtonIntegrator::run(Scene& scene) {
  const auto n = static_cast<long long>(scene.bodies.size());
#pragma omp parallel for schedule(static) if (n > 512)
  for (long long i = 0; i < n; ++i) integrateBody(scene, static_cast<std::size_t>(i));
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "NewtonIntegrator.hpp"

#include <algorithm>
#include <limits>

#include "sudodem/Log.hpp"
#include "sudodem/UnbalancedForce.hpp"

namespace sudodem {

void NewtonIntegrator::declare(Declaration<NewtonIntegrator>& d) {
  d.real("damping", &NewtonIntegrator::damping, 0.2,
         "local (non-viscous) damping ratio, applied to each acceleration component; gravity included")
      .range(0, 1);
  // Engines that balance forces (the triaxial servo's unbalanced force) read gravity.x/y/z.
  d.vector3("gravity", &NewtonIntegrator::gravity, {0, 0, 0}, "gravitational acceleration").units("m/s^2");
  d.boolean("exactAsphericalRot", &NewtonIntegrator::exactAsphericalRot, true,
            "integrate aspherical bodies through their angular momentum (false: as if spherical)");
  d.ignored("isSuperquadrics", ParamType::Int, 0,
            "SudoDEM's shape-family switch; accepted and ignored: every aspherical shape is integrated through its "
            "angular momentum")
      .range(0, 4);
  d.ignored("isSuperellipse", ParamType::Bool, false,
            "SudoDEM's 2D integrator switch (sudodem2d); accepted and ignored: a 2D scene (\"dimension\": 2) "
            "integrates every body in the plane");
  d.attribute(
      "kineticEnergy", [](const NewtonIntegrator& n) { return n.scene_ != nullptr ? kineticEnergy(*n.scene_) : 0.0; },
      "translational plus rotational kinetic energy of the bodies that are not fixed");
  d.attribute(
      "unbalancedForce",
      [](const NewtonIntegrator& n) {
        return n.scene_ != nullptr ? unbalancedForce(*n.scene_, n.gravity) : std::numeric_limits<Real>::infinity();
      },
      "mean |net force + weight| on the movable bodies over the mean contact force (SudoDEM's and YADE's "
      "unbalanced force ratio: 0 in static equilibrium; infinite without a force-carrying contact)");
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

namespace {

/// dq/dt for body-frame angular velocity w: q * (0, w) / 2.
inline Quaternionr qdot(const Vector3r& wBody, const Quaternionr& q) {
  const Quaternionr w(0, wBody.x(), wBody.y(), wBody.z());
  Quaternionr d = q * w;
  d.coeffs() *= 0.5;
  return d;
}

}  // namespace

namespace {

/// |x|^2 = 1 + d with d of order (w dt)^2: 1 / sqrt(1 + d) by its series while the first
/// neglected term (35/128 d^4) is below the rounding, i.e. for turns up to 1e-2 rad per step
/// (a square root and a division were the latency of the rotation update).
inline void normalise(Quaternionr& x) {
  const Real d = x.coeffs().squaredNorm() - 1;
  x.coeffs() *= std::abs(d) < 1e-4 ? 1 - d * (0.5 - d * (0.375 - 0.3125 * d)) : 1 / std::sqrt(1 + d);
}

/// Angular-momentum leapfrog (quaternion form) of N aspherical bodies, with first-order
/// damping of the torque as SudoDEM applies to aspherical bodies. One body's update is a
/// single chain of dependent rotations and normalisations, so the bodies go statement by
/// statement together (on copies, which cannot alias) and the processor overlaps their
/// chains; each lane computes exactly what a body alone would.
template <int N>
void leapfrogLanes(BodyStore& b, Real dt, Real damping, const std::size_t* ids) {
  Vector3r M[N], invI[N], L[N], wHalf[N];
  Quaternionr q[N], qHalf[N];
  for (int l = 0; l < N; ++l) {
    const std::size_t i = ids[l];
    const std::uint8_t blocked = b.blockedDOFs[i];
    const Vector3r& w = b.angVel[i];
    M[l] = b.torque[i];
    for (int k = 0; k < 3; ++k) {
      if (blocked & (1u << (k + 3)))
        M[l][k] = 0;
      else
        M[l][k] *= 1 - damping * sgn(M[l][k] * w[k]);
    }
    L[l] = b.angMom[i];
    q[l] = b.ori[i];
    // Three divisions instead of six; rotations as quaternion products, not matrices.
    invI[l] = b.inertia[i].cwiseInverse();
  }
  for (int l = 0; l < N; ++l) {
    const Vector3r wn = (q[l].conjugate() * (L[l] + 0.5 * dt * M[l])).cwiseProduct(invI[l]);
    qHalf[l] = q[l];
    qHalf[l].coeffs() += 0.5 * dt * qdot(wn, q[l]).coeffs();
    L[l] += dt * M[l];
  }
  for (int l = 0; l < N; ++l) normalise(qHalf[l]);
  // The body-frame angular velocity of the half step, taken in the half-step orientation
  // (SudoDEM takes it in the orientation at the start of the step, which makes the
  // orientation update first order and lets the kinetic energy of a torque-free body drift).
  for (int l = 0; l < N; ++l) wHalf[l] = (qHalf[l].conjugate() * L[l]).cwiseProduct(invI[l]);
  for (int l = 0; l < N; ++l) q[l].coeffs() += dt * qdot(wHalf[l], qHalf[l]).coeffs();
  for (int l = 0; l < N; ++l) normalise(q[l]);
  for (int l = 0; l < N; ++l) {
    const std::size_t i = ids[l];
    b.angMom[i] = L[l];
    b.ori[i] = q[l];
    b.angVel[i] = q[l] * wHalf[l];
  }
}

/// The orientation q turned by the angle |w| h about w: q' = (cos x, sin(x) w / |w|) q
/// with x = |w| h / 2. For x^2 < 1e-4 (turns below 0.02 rad per step, the rule in DEM,
/// where a surface point moves a small part of the radius per step) cos x and sin(x) / x
/// by their series to x^6: the first neglected terms, x^8 / 8! and x^8 / 9!, are below
/// 1e-20, a ten-thousandth of the rounding; so neither |w| (a square root), w / |w| (three
/// divisions) nor sincos is needed. The product is normalised by the series of
/// 1 / sqrt(1 + d) (|d| ~ 1e-16). Larger turns take the closed form. The result differs
/// from the angle-axis form with libm's sincos by rounding only (a few 1e-16); nothing of
/// a sphere's motion reads its orientation.
/// The small turn's product before normalisation (x2 = (|w| h / 2)^2 < 1e-4): the series
/// below, shared by sphereTurn and sphereTurnLanes so that both compute the same bits.
[[gnu::always_inline]] inline Quaternionr smallTurn(const Quaternionr& q, const Vector3r& w, Real x2, Real h) {
  const Real c = 1 - x2 * (0.5 - x2 * (1.0 / 24 - x2 * (1.0 / 720)));
  const Real s = 0.5 * h * (1 - x2 * (1.0 / 6 - x2 * (1.0 / 120 - x2 * (1.0 / 5040))));
  return Quaternionr(c, s * w.x(), s * w.y(), s * w.z()) * q;
}

[[gnu::always_inline]] inline Quaternionr sphereTurn(const Quaternionr& q, const Vector3r& w, Real wn2, Real h) {
  const Real x2 = 0.25 * wn2 * h * h;
  Quaternionr r;
  if (x2 < 1e-4) {
    r = smallTurn(q, w, x2, h);
  } else {
    const Real wn = std::sqrt(wn2);
    r = AngleAxisr(wn * h, w / wn) * q;
  }
  normalise(r);
  return r;
}

/// sphereTurn of N bodies at once, statement by statement: one turn is a chain of
/// dependent multiplications (the series, the product, the normalisation) that left the
/// processor waiting; N independent chains overlap. Each lane computes exactly what
/// sphereTurn computes for its body. A lane with a large turn sends the group through
/// sphereTurn one by one (rare: the rule in DEM is small turns per step).
template <int N>
[[gnu::always_inline]] inline void sphereTurnLanes(Quaternionr* ori, const Vector3r* angVel, Real h,
                                                   const std::size_t* ids) {
  Vector3r w[N];
  Real wn2[N], x2[N];
  bool small = true;
  for (int l = 0; l < N; ++l) {
    w[l] = angVel[ids[l]];
    wn2[l] = w[l].squaredNorm();
    x2[l] = 0.25 * wn2[l] * h * h;
    small = small && x2[l] < 1e-4;
  }
  if (!small) {
    for (int l = 0; l < N; ++l) ori[ids[l]] = sphereTurn(ori[ids[l]], w[l], wn2[l], h);
    return;
  }
  Quaternionr r[N];
  for (int l = 0; l < N; ++l) r[l] = smallTurn(ori[ids[l]], w[l], x2[l], h);
  for (int l = 0; l < N; ++l) normalise(r[l]);
  for (int l = 0; l < N; ++l) ori[ids[l]] = r[l];
}

}  // namespace

void NewtonIntegrator::run(Scene& scene) {
  auto& b = scene.bodies;
  const auto n = static_cast<long long>(b.size());
  const Real dt = scene.dt, lambda = damping, halfDt = 0.5 * scene.dt;
  const Vector3r g = gravity;
  // Raw arrays: the loop is the hottest per-body code of a step.
  Vector3r* pos = b.pos.data();
  Vector3r* vel = b.vel.data();
  Vector3r* angVel = b.angVel.data();
  Quaternionr* ori = b.ori.data();
  const Vector3r* force = b.force.data();
  const Vector3r* torque = b.torque.data();
  const Vector3r* inertia = b.inertia.data();
  const Real* mass = b.mass.data();
  const std::uint8_t* blockedDOFs = b.blockedDOFs.data();
  const std::uint8_t* aspherical = b.aspherical.data();
  const bool exact = exactAsphericalRot;
  const bool undamped = lambda == 0;
  // SudoDEM's second-order local damping: a <- a (1 - damping sgn(a (v + a dt/2))).
  auto damped = [lambda, halfDt](Real a, Real v) {
    // Undamped, a (1 - 0 sgn) is a, bit for bit: the sign is not needed.
    if (lambda == 0) return a;
    const Real s = a * (v + halfDt * a);
    return a * (1 - lambda * static_cast<Real>((s > 0) - (s < 0)));
  };
  // Returns what the body still needs: its aspherical rotation, its sphere turn, or nothing.
  // Inlined into the block loop: called per body, the captured arrays were loaded again
  // through the closure at every use.
  // By value, and copied again into each block (below): captured by reference, every
  // array pointer was loaded anew through the closures after each store of a body's
  // vector, since Eigen stores through a type that may alias anything.
  enum Pending { kDone, kAspherical, kSphereTurn };
  auto one = [=](long long ii) __attribute__((always_inline))->Pending {
    // The captured values as locals: a store to a body array (a double) may alias a
    // captured double, so every use loaded dt, g and the damping again.
    const Real h = dt;
    const Vector3r grav = g;
    const auto damp = damped;
    const auto i = static_cast<std::size_t>(ii);
    const std::uint8_t blocked = blockedDOFs[i];
    const Vector3r f = force[i];
    // Local copies, stored back whole: the components updated one by one and then read
    // as a vector (pos += dt v) made the processor wait for each store to reach the cache
    // (a failed store-to-load forwarding, a fifth of the loop's time). Same arithmetic.
    Vector3r v = vel[i];
    Vector3r w = angVel[i];
    if (blocked == 0 && undamped) {
      // The common free, undamped body: the same operations as below, component for
      // component, as vector operations without a test per component.
      const Real invM = 1 / mass[i];
      v += h * (f * invM + grav);
      vel[i] = v;
      if (exact && aspherical[i]) {
        pos[i] += h * v;
        return kAspherical;
      }
      w += h * torque[i].cwiseQuotient(inertia[i]);
      angVel[i] = w;
    } else if (blocked != DOF_ALL) {
      const Real invM = 1 / mass[i];
      for (int k = 0; k < 3; ++k) {
        if (blocked & (1u << k)) continue;  // the velocity stays as prescribed
        v[k] += h * damp(f[k] * invM + grav[k], v[k]);
      }
      vel[i] = v;
      if (exact && aspherical[i]) {
        pos[i] += h * v;
        return kAspherical;  // the rotation goes with another body's (leapfrogLanes)
      }
      const Vector3r t = torque[i], inert = inertia[i];
      for (int k = 0; k < 3; ++k) {
        if (blocked & (1u << (k + 3))) continue;
        w[k] += h * damp(t[k] / inert[k], w[k]);
      }
      angVel[i] = w;
    }
    // Spherical rotation (also for fixed bodies turning at a prescribed angular velocity),
    // later, with other bodies' (sphereTurnLanes); angVel[i] holds w.
    pos[i] += h * v;
    return w.squaredNorm() > 0 ? kSphereTurn : kDone;
  };
  // Bodies in blocks; a block's aspherical bodies rotate four at a time (two lanes left the
  // processor waiting on the chains' latency), the rest of a block in a pair and alone.
  constexpr long long kBlock = 64;
  auto block = [&](long long first) {
    const auto local = one;
    const long long last = std::min(first + kBlock, n);
    std::size_t pending[4];
    std::size_t turns[kBlock];
    int count = 0, nTurns = 0;
    for (long long ii = first; ii < last; ++ii) {
      const Pending what = local(ii);
      if (what == kDone) continue;
      if (what == kSphereTurn) {
        turns[nTurns++] = static_cast<std::size_t>(ii);
        continue;
      }
      pending[count++] = static_cast<std::size_t>(ii);
      if (count == 4) {
        leapfrogLanes<4>(b, dt, lambda, pending);
        count = 0;
      }
    }
    if (count >= 2) leapfrogLanes<2>(b, dt, lambda, pending);
    if (count == 3) leapfrogLanes<1>(b, dt, lambda, pending + 2);
    if (count == 1) leapfrogLanes<1>(b, dt, lambda, pending);
    int t = 0;
    for (; t + 4 <= nTurns; t += 4) sphereTurnLanes<4>(ori, angVel, dt, turns + t);
    for (; t < nTurns; ++t) sphereTurnLanes<1>(ori, angVel, dt, turns + t);
  };
  const long long blocks = (n + kBlock - 1) / kBlock;
  // An OpenMP region costs microseconds even on one thread: small scenes loop plainly.
  if (n > 512 && scene.threads > 1) {
#pragma omp parallel for schedule(static)
    for (long long k = 0; k < blocks; ++k) block(k * kBlock);
  } else {
    for (long long k = 0; k < blocks; ++k) block(k * kBlock);
  }
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "ContactProbe.hpp"

#include <algorithm>
#include <cmath>

#include "sudodem/PlaneShape.hpp"

namespace sudodem::conformance {

namespace {

int addBody(Scene& scene, std::shared_ptr<Shape> s, std::shared_ptr<Material> m) {
  auto& b = scene.bodies;
  m->index = static_cast<int>(scene.materials.size());
  scene.materials.push_back(m);
  const BodyId id = b.add(s, m->index, Vector3r::Zero());
  const auto i = static_cast<std::size_t>(id);
  const MassProperties mp = s->massProperties(m->density);
  b.mass[i] = mp.mass;
  b.inertia[i] = mp.inertia;
  b.blockedDOFs[i] = s->fixedByDefault() ? DOF_ALL : DOF_NONE;
  return id;
}

}  // namespace

ContactProbe::ContactProbe(std::shared_ptr<Shape> s1, std::shared_ptr<Material> m1, std::shared_ptr<Shape> s2,
                           std::shared_ptr<Material> m2, const GeomFunctor& ig2, const PhysFunctor& ip2,
                           bool ip2Swapped, const LawFunctor& law)
    : ig2_(ig2), ip2_(ip2), ip2Swapped_(ip2Swapped), law_(law) {
  scene_.dt = 1e-6;
  const auto* plane1 = dynamic_cast<const PlaneShape*>(s1.get());
  const Real r1 = plane1 ? 0 : s1->boundingRadius(), r2 = s2->boundingRadius();
  // Oblique on purpose: no symmetry of the shapes' axes hides an error.
  dir_ = Vector3r(1, 0.37, 0.21).normalized();
  if (plane1 != nullptr) {
    dir_ = Vector3r::Unit(plane1->axis) * (plane1->sense < 0 ? -1.0 : 1.0);
  }
  reach_ = r1 + r2;
  size_ = plane1 ? r2 : std::min(r1, r2);
  addBody(scene_, std::move(s1), std::move(m1));
  addBody(scene_, std::move(s2), std::move(m2));
  // A little tilt of body 2 about an axis off its principal ones.
  scene_.bodies.ori[1] = Quaternionr(AngleAxisr(0.3, Vector3r(0.2, 1, 0.4).normalized()));
}

ContactProbe::Result ContactProbe::evaluate(Contact& c, bool fresh) {
  Result r;
  if (!ig2_.invoke(scene_, c) || c.geom == nullptr) {
    c.reset();
    return r;
  }
  if (fresh || c.phys == nullptr) {
    const Material& a =
        *scene_.materials[static_cast<std::size_t>(scene_.bodies.material[static_cast<std::size_t>(c.id1)])];
    const Material& b =
        *scene_.materials[static_cast<std::size_t>(scene_.bodies.material[static_cast<std::size_t>(c.id2)])];
    if (ip2Swapped_) {
      ip2_.invoke(scene_, b, a, c);
    } else {
      ip2_.invoke(scene_, a, b, c);
    }
  }
  r.depth = c.geom->penetrationDepth;
  r.normal = c.geom->normal;
  if (!law_.invoke(scene_, c)) {
    c.reset();
    return r;
  }
  r.touching = true;
  r.force1 = c.phys->force;
  r.torque1 = c.phys->torque1;
  r.torque2 = c.phys->torque2;
  return r;
}

ContactProbe::Result ContactProbe::probe(Real d, bool swapped) {
  auto& b = scene_.bodies;
  b.pos[1] = d * dir_;
  for (std::size_t i = 0; i < 2; ++i) {
    b.vel[i].setZero();
    b.angVel[i].setZero();
  }
  Contact c;
  c.id1 = swapped ? 1 : 0;
  c.id2 = swapped ? 0 : 1;
  return evaluate(c, true);
}

Real ContactProbe::touchDistance() {
  Real hi = std::isfinite(reach_) ? reach_ * 1.01 : 1.0;
  // A functor that reports overlap beyond the bounding radii still has a first touch;
  // the caller compares it with reach().
  for (int i = 0; i < 20 && probe(hi).depth > 0; ++i) hi *= 2;
  if (probe(hi).depth > 0) return -1;
  Real lo = 0.5 * hi;
  for (int i = 0; i < 60 && !(probe(lo).depth > 0); ++i) lo *= 0.5;
  if (!(probe(lo).depth > 0)) return -1;
  for (int i = 0; i < 60; ++i) {
    const Real mid = 0.5 * (lo + hi);
    (probe(mid).depth > 0 ? lo : hi) = mid;
  }
  return hi;
}

ContactProbe::Cycle ContactProbe::cycle(const std::vector<Vector3r>& waypoints, int stepsPerLeg) {
  Cycle out;
  auto& b = scene_.bodies;
  const Vector3r start = b.pos[1];
  std::vector<Vector3r> path;
  path.push_back(start + waypoints.front());
  for (std::size_t w = 1; w < waypoints.size(); ++w) {
    for (int k = 1; k <= stepsPerLeg; ++k) {
      const Real t = static_cast<Real>(k) / stepsPerLeg;
      path.push_back(start + waypoints[w - 1] + t * (waypoints[w] - waypoints[w - 1]));
    }
  }
  Contact c;
  c.id1 = 0;
  c.id2 = 1;
  Vector3r prevForce2 = Vector3r::Zero();
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Vector3r prev = k > 0 ? path[k - 1] : path[0];
    b.pos[1] = path[k];
    b.vel[1] = (path[k] - prev) / scene_.dt;
    const bool fresh = c.geom == nullptr;
    const Result r = evaluate(c, fresh);
    const Vector3r f2 = r.touching ? Vector3r(-r.force1) : Vector3r::Zero();
    if (r.touching) ++out.touchingSteps;
    out.maxForce = std::max(out.maxForce, f2.norm());
    if (k > 0) {
      out.work += 0.5 * (prevForce2 + f2).dot(path[k] - prev);
      out.pathLength += (path[k] - prev).norm();
    }
    prevForce2 = f2;
  }
  b.pos[1] = start;
  b.vel[1].setZero();
  return out;
}

}  // namespace sudodem::conformance

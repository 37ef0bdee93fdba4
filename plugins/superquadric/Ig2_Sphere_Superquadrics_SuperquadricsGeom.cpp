// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Sphere_Superquadrics_SuperquadricsGeom.hpp"

#include <memory>

#include "Ig2_Superquadrics_Superquadrics_SuperquadricsGeom.hpp"
#include "SeparationHint.hpp"
#include "Superquadrics.hpp"
#include "SuperquadricsGeom.hpp"

namespace sudodem {

Ig2_Sphere_Superquadrics_SuperquadricsGeom::Ig2_Sphere_Superquadrics_SuperquadricsGeom(const Params& p)
    : GeomFunctor(p), solver(Ig2_Superquadrics_Superquadrics_SuperquadricsGeom::solverFrom(p)) {}

Schema Ig2_Sphere_Superquadrics_SuperquadricsGeom::schema() {
  Schema s = Component::baseSchema();
  Ig2_Superquadrics_Superquadrics_SuperquadricsGeom::addSolverParams(s);
  return s;
}

bool Ig2_Sphere_Superquadrics_SuperquadricsGeom::go(const Scene& scene, Contact& c) const {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Real r = b.shape[i1]->boundingRadius();
  const auto& s2 = static_cast<const Superquadrics&>(*b.shape[i2]);
  const Vector3r d = b.pos[i2] - b.pos[i1];
  const Real reach = r + s2.boundingRadius();
  if (d.squaredNorm() > reach * reach) return false;
  const ConvexBody A = ConvexBody::sphere(r, b.pos[i1]);
  const ConvexBody B = ConvexBody::superquadric(s2, b.pos[i2], b.ori[i2]);
  const bool warm = c.geom != nullptr;
  if (!warm && separation_hint::provesSeparation(c, A, B)) return false;
  const CommonNormalResult res =
      solver.solve(A, B, warm ? predictedNormal(static_cast<const SuperquadricsGeom&>(*c.geom)) : d, warm);
  if (!res.touching) separation_hint::store(c, res.normal);
  if (!res.touching || !(res.depth > 0)) return false;
  const bool isNew = !c.geom;
  if (isNew) c.geom = std::make_unique<SuperquadricsGeom>();
  auto& g = static_cast<SuperquadricsGeom&>(*c.geom);
  g.point1 = res.point1;
  g.point2 = res.point2;
  g.contactPoint = 0.5 * (res.point1 + res.point2);
  g.penetrationDepth = res.depth;
  g.solverIterations = res.iterations;
  g.precompute(scene, c.id1, c.id2, res.normal, isNew);
  return true;
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_Superellipse_Superellipse_SuperellipseGeom.hpp"

#include <cmath>

#include "sudodem/SeparationHint.hpp"

namespace sudodem {

bool Ig2_Superellipse_Superellipse_SuperellipseGeom::touch(const PlanarContact& solver, const Scene& scene,
                                                           const ConvexBody& A, const ConvexBody& B, Contact& c,
                                                           SuperellipseGeom* geom) {
  PlanarContactResult r;
  if (geom != nullptr) {
    r = solver.refine(A, B, geom->angle);
  } else {
    // Last step's separating direction usually still separates (one overlap evaluation);
    // else a Newton search from it, which settles most approaching pairs, and a contact
    // that starts takes the global minimum.
    const Vector3r h = separation_hint::direction(c);
    if (h[0] != 0 || h[1] != 0) {
      const Real theta = std::atan2(h[1], h[0]);
      if (PlanarContact::overlap(A, B, theta) < 0) return false;
      r = solver.refine(A, B, theta);
    }
    if (r.touching || (h[0] == 0 && h[1] == 0)) r = solver.cold(A, B);
  }
  if (!r.touching) {
    separation_hint::store(c, r.normal);
    return false;
  }
  const bool isNew = geom == nullptr;
  SuperellipseGeom& g = isNew ? create(c) : *geom;
  g.update(scene, c.id1, c.id2, r.normal, r.angle, r.point1, r.point2, r.depth, r.evaluations, isNew, false);
  return true;
}

bool Ig2_Superellipse_Superellipse_SuperellipseGeom::go(const Scene& scene, const Superellipse& s1,
                                                        const Superellipse& s2, Contact& c,
                                                        SuperellipseGeom* geom) const {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Vector3r d = b.pos[i2] - b.pos[i1];
  const Real reach = s1.boundingRadius() + s2.boundingRadius();
  if (d.squaredNorm() > reach * reach) return false;
  return touch(solver(), scene, ConvexBody::placed(s1, b.pos[i1], b.ori[i1]),
               ConvexBody::placed(s2, b.pos[i2], b.ori[i2]), c, geom);
}

}  // namespace sudodem

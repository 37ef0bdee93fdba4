// SPDX-License-Identifier: GPL-3.0-or-later
#include "Ig2_ConvexShape_ConvexShape_PolySuperellipsoidGeom.hpp"

#include "Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom.hpp"
#include "sudodem/SphereShape.hpp"

namespace sudodem {

namespace {

ConvexBody placedBody(const ConvexShape& s, const Vector3r& x, const Quaternionr& q) {
  if (const auto* pse = dynamic_cast<const PolySuperellipsoid*>(&s))
    return Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom::body(*pse, x, q);
  if (dynamic_cast<const SphereShape*>(&s) != nullptr) {
    ConvexBody b = ConvexBody::unturned(s, x);
    b.smooth = true;
    return b;
  }
  ConvexBody b = ConvexBody::placed(s, x, q);
  b.blocky = true;
  return b;
}

}  // namespace

bool Ig2_ConvexShape_ConvexShape_PolySuperellipsoidGeom::go(const Scene& scene, const ConvexShape& s1,
                                                            const ConvexShape& s2, Contact& c,
                                                            PolySuperellipsoidGeom* geom) const {
  const auto& b = scene.bodies;
  const auto i1 = static_cast<std::size_t>(c.id1), i2 = static_cast<std::size_t>(c.id2);
  const Vector3r d = b.pos[i2] - b.pos[i1];
  const Real reach = s1.boundingRadius() + s2.boundingRadius();
  if (d.squaredNorm() > reach * reach) return false;
  return Ig2_PolySuperellipsoid_PolySuperellipsoid_PolySuperellipsoidGeom::touch(
      solver, scene, placedBody(s1, b.pos[i1], b.ori[i1]), placedBody(s2, b.pos[i2], b.ori[i2]), c, geom, false);
}

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "sudodem/SurfaceMesh.hpp"
#include "sudodem/Types.hpp"

namespace sudodem {

/// The closed prism of a convex outline in the x-y plane extruded to z = +-thickness/2:
/// the outline's points (counter-clockwise seen from +z, z ignored) at both ends, each side
/// quad as two triangles, both ends fanned from the centre of the body frame (inside a
/// convex outline about the body's centre). Triangles face outward (counter-clockwise seen
/// from outside). Vertices: bottom ring, top ring, bottom centre, top centre.
/// What a 2D shape's surfaceMesh is: the pictures show the slab the mass is computed for
/// (SudoDEM's z_dim), not a lamina.
SurfaceMesh extrudedOutline(const std::vector<Vector3r>& outline, Real thickness);

}  // namespace sudodem

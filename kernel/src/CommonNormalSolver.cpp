// SPDX-License-Identifier: GPL-3.0-or-later
#include "sudodem/CommonNormalSolver.hpp"

namespace sudodem {

// The search on two ConvexShapes read through their virtual interface, compiled once here
// for every plugin; a plugin's own body type instantiates the template where it is used.
template CommonNormalResult CommonNormalSolver::solve<ConvexBody>(const ConvexBody&, const ConvexBody&, const Vector3r&,
                                                                  bool, convex::EpaCache*) const;

}  // namespace sudodem

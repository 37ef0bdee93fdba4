// SPDX-License-Identifier: GPL-3.0-or-later
#include "SuperquadricBody.hpp"

namespace sudodem {

template CommonNormalResult CommonNormalSolver::solve<SuperquadricBody>(const SuperquadricBody&,
                                                                        const SuperquadricBody&, const Vector3r&, bool,
                                                                        convex::EpaCache*) const;

}  // namespace sudodem

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "Superellipse.hpp"
#include "SuperellipseGeom.hpp"
#include "sudodem/ConvexBody.hpp"
#include "sudodem/Functors.hpp"
#include "sudodem/PlanarContact.hpp"

namespace sudodem {

/// Two superellipses of a 2D scene: the SDK's planar contact search (sudodem/PlanarContact.hpp,
/// the minimum over the normal's angle of the support overlap), warm-started from last
/// step's normal; a pair not yet touching keeps a separating direction
/// (sudodem/SeparationHint.hpp) and a new contact takes the global minimum (cold start).
/// Depth = the minimum overlap, normal from body 1 to body 2, contact point midway between
/// the two support points (SudoDEM's).
class Ig2_Superellipse_Superellipse_SuperellipseGeom final
    : public Ig2For<Superellipse, Superellipse, SuperellipseGeom> {
 public:
  static constexpr const char* kTypeName = "Ig2_Superellipse_Superellipse_SuperellipseGeom";
  static constexpr const char* kTypeDoc =
      "Contact of two 2D superellipses (planar support-overlap minimum over the normal's angle, warm-started).";
  static void declare(Declaration<Ig2_Superellipse_Superellipse_SuperellipseGeom>& d) { declareSolverParams(d); }
  bool go(const Scene& scene, const Superellipse& s1, const Superellipse& s2, Contact& c,
          SuperellipseGeom* geom) const override;

  /// The solver's parameters as functor attributes (every functor of this plugin that
  /// searches has them).
  template <class F>
  static void declareSolverParams(Declaration<F>& d) {
    d.integer("coldSamples", &F::coldSamples, 64,
              "directions sampled over the circle when a contact starts (each local minimum is refined)")
        .min(8);
  }

  /// The search for bodies A and B (body 1 and body 2 of c), shared by the functors of
  /// this plugin.
  static bool touch(const PlanarContact& solver, const Scene& scene, const ConvexBody& A, const ConvexBody& B,
                    Contact& c, SuperellipseGeom* geom);
  PlanarContact solver() const {
    PlanarContact p;
    p.coldSamples = coldSamples;
    return p;
  }

  int coldSamples = 64;
};

}  // namespace sudodem

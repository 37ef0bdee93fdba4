// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "sudodem/ConvexShape.hpp"
#include "sudodem/Declaration.hpp"
#include "sudodem/ParamError.hpp"

namespace sudodem {

/// The family of SudoDEM's GJK particles: a convex "core" given by its support mapping
/// (sphere, polyhedron, cone, cylinder, cuboid), rounded by a margin. The particle is the
/// core dilated by a ball of radius `margin`: contacts between particles and with walls see
/// the rounded shape (both margins count; docs/shapes/gjk.md), mass and inertia are the
/// core's (as in SudoDEM). The core is centred on its centroid and given in its principal
/// frame, so the body's position is the centroid and its orientation the principal axes.
///
/// The ConvexShape interface describes the core; the contact functors add the margin.
class GJKParticle : public ConvexShape {
 public:
  static constexpr const char* kTypeName = "GJKParticle";
  using Super = ConvexShape;

  /// Rounding radius (>= 0).
  Real margin = 0;

  /// Radius of a ball about the centroid that holds the core (the particle: + margin).
  virtual Real coreBoundingRadius() const = 0;
  /// Bounding radius of the rounded particle.
  Real boundingRadius() const override { return coreBoundingRadius() + margin; }
  bool aspherical() const override { return true; }
  /// True for a ball core (GJKSphere): the pair functor's closed form. A flag, not a type
  /// test: comparing the type_info of two different types ends in a strcmp of their names.
  bool ballCore() const { return ballCore_; }
  /// True when supportValue is exact and costs no more than a support point (no scan of
  /// vertices): a pair not yet touching is then proven apart by its hint direction from the
  /// support values and the orientations alone, before any rotation matrix is made.
  bool cheapSupportValue() const { return cheapSupportValue_; }
  /// The rounded particle's surface: the core's support points pushed out by the margin
  /// along each direction (the support of the core plus a ball).
  SurfaceMesh surfaceMesh(int resolution) const override { return SurfaceMesh::fromSupport(*this, resolution, margin); }
  /// The core's vertices (body frame) when the core is a polytope, else empty: a wall
  /// contact spreads its point over the vertices that touch (a face resting on the wall
  /// pushes at its centre, not at one corner).
  virtual const std::vector<Vector3r>& coreVertices() const {
    static const std::vector<Vector3r> none;
    return none;
  }

  /// The feature of the core that faces a direction, for the contact patch of two particles
  /// (ContactPatch.hpp): `count` points in the body frame, 1 a vertex, 2 an edge or a
  /// straight line of a curved surface, 3 or more a planar face (its boundary in order).
  /// count 0: no feature (a ball, or a face with more than kMaxPoints corners): the contact
  /// keeps GJK's point.
  struct Feature {
    static constexpr int kMaxPoints = 16;
    int count = 0;
    Vector3r p[kMaxPoints];
  };
  /// A face counts as facing unit direction n (body frame) when its outward normal is within
  /// this angle's cosine of n, an edge or straight line when it is within the angle of
  /// perpendicular to n (kFeatureSin): faces of resting bodies are parallel to far less, and
  /// a face tilted more touches only along its lowest edge, which the edge feature covers.
  static constexpr Real kFeatureCos = 0.99875;   // cos(0.05)
  static constexpr Real kFeatureSin = 0.049979;  // sin(0.05)
  virtual void contactFeature(const Vector3r& n, Feature& out) const {
    (void)n;
    out.count = 0;
  }

  /// The margin parameter, declared by every concrete shape (declarationOf<T> reads T::declare
  /// only, not the bases').
  template <class T>
  static void declareMargin(Declaration<T>& d) {
    d.real("margin", &GJKParticle::margin, 0,
           "rounding radius: the particle is the core dilated by a ball of this radius (contacts see it, "
           "mass and inertia are the core's)")
        .min(0)
        .units("m");
  }

 protected:
  bool ballCore_ = false;
  bool cheapSupportValue_ = false;
  /// For configure(): the schema checks the margin, this guards construction without the
  /// kernel's validation (make() in tests and tools).
  void checkMargin() const {
    if (!(margin >= 0) || !std::isfinite(margin)) throw ParamError("/margin", "margin must be a finite length >= 0");
  }
  /// A positive finite size, or ParamError at `pointer`.
  static void checkPositive(Real v, const char* pointer, const char* what) {
    if (!(v > 0) || !std::isfinite(v))
      throw ParamError(pointer, std::string(what) + " must be a positive finite length");
  }
};

}  // namespace sudodem

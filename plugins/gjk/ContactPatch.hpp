// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "GJKParticle.hpp"

namespace sudodem {

/// Where two GJK particles whose features lie against each other (face on face, edge on
/// face, parallel edges) are pushed: the centroid of the contact patch weighted by the local
/// overlap of the rounded bodies.
///
/// GJK's closest points are one point of such a patch, and which one flips with the sign of
/// the relative tilt; the torque of the contact force then switches from one side of the
/// patch to the other in a single step and keeps stacked bodies rocking (a bang-bang torque
/// whose chatter survives any damping: an angular velocity of about (torque / inertia) dt).
/// Here the two features, seen along the contact normal, are clipped against each other in
/// the contact plane (Sutherland-Hodgman for two faces, parametric clipping for an edge),
/// the result is clipped again to where the local overlap
///   w(q) = margin1 + margin2 - (height of body 2's feature - height of body 1's feature)
/// is positive (w is linear on it: both features are flat), and the force point is the
/// centroid of the patch with density w. It moves continuously with the poses, and a tilt
/// shifts it towards the deeper side: a restoring torque that grows with the tilt, as a
/// distributed contact pressure gives. Force and point derive from one energy, kn E / 2: E
/// is the mean of w+^2 over the features' common area (a uniform bed of springs) while all
/// of it touches, blended into the deepest overlap squared (an edge's or a vertex's contact)
/// as the patch lifts off, and the force and its point are E's gradient with respect to the
/// normal approach and the two tilts (see ContactPatch.cpp). A force put anywhere else (the
/// blended depth at the weighted centroid, or GJK's point) does work on a rocking body that
/// no potential stores and pumps energy into a pile at rest. No heap allocation (fixed
/// buffers on the stack).
class ContactPatch {
 public:
  /// Features of body 1 (facing +n) and body 2 (facing -n) in global coordinates, the contact
  /// plane through `origin` with unit normal n (from body 1 to body 2) and the sum of the
  /// margins. True with `centre` (a point of that plane, the force point) and `depth` (what
  /// the law turns into the normal force, kn depth) and `twistRadius` (the r.m.s. distance
  /// of the touching area or stretch from its centre: the arm of the friction against a turn
  /// about the normal) set when the features overlap over a segment or an area with positive
  /// local overlap; false (keep GJK's point) for a vertex, crossing edges, or a patch with no
  /// overlap.
  static bool centre(const Vector3r* p1, int n1, const Vector3r* p2, int n2, const Vector3r& origin, const Vector3r& n,
                     Real marginSum, Vector3r& centre, Real& depth, Real& twistRadius);
  /// The same with each feature given in its body's frame (global x = pos + R x): the
  /// functor's call, which projects the points without placing them first. Equal to the
  /// call above on the placed points up to rounding.
  static bool centre(const Vector3r* p1, int n1, const Matrix3r& R1, const Vector3r& pos1, const Vector3r* p2, int n2,
                     const Matrix3r& R2, const Vector3r& pos2, const Vector3r& origin, const Vector3r& n,
                     Real marginSum, Vector3r& centre, Real& depth, Real& twistRadius);

  /// The energy measure E of the same contact (the potential is kn E / 2; a length squared)
  /// whose gradient `centre` returns as force and point, or NaN where `centre` is false: for
  /// tests of that gradient.
  static Real energy(const Vector3r* p1, int n1, const Vector3r* p2, int n2, const Vector3r& origin, const Vector3r& n,
                     Real marginSum);

  /// The most vertices a clipped patch can have: two features' corners plus the overlap cut.
  static constexpr int kMaxVertices = 2 * GJKParticle::Feature::kMaxPoints + 2;
};

}  // namespace sudodem

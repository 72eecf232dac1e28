// The yes/no answer FCL's collide gives for a pair of convex primitives, without the work it
// does after the answer is known.
//
// For the shape pairs it has no closed-form test for (capsule, cylinder, cone, ellipsoid or
// convex hull against anything but a sphere, a plane or a half-space; box against those),
// FCL 0.7's independent GJK solver runs GJK and, when GJK finds the origin inside the
// Minkowski difference, always runs EPA for a penetration depth, even when the request asks
// for no contact. EPA allocates two arrays and expands a polytope, a large cost wherever shapes
// often overlap (the end effector's free-flying checks of a shelf place). EPA never reports failure
// (its fallback is a zero-depth contact), so "GJK says inside" is exactly FCL's verdict:
// ConvexIntersect runs the same GJK with the same initial guess, iteration cap and tolerance,
// and stops there; before it, a few iterations of its own settle the pairs a plane separates
// by more than the tolerance, where FCL's GJK would go on to the distance (see the .cc). Pairs
// FCL answers in closed form are left to fcl::collide.
#pragma once

#include <fcl/fcl.h>

namespace jist {

/// True when fcl::collide with GST_INDEP decides this pair by GJK (then ConvexIntersect gives
/// its answer); false for the pairs it has a closed-form test for.
bool DecidedByGjk(fcl::NODE_TYPE a, fcl::NODE_TYPE b);

/// FCL's GJK verdict for two convex shapes: true when they overlap. `tolerance` is the
/// request's gjk_tolerance. Allocates nothing.
bool ConvexIntersect(const fcl::ShapeBased& a, const fcl::Transform3d& X_a,
                     const fcl::ShapeBased& b, const fcl::Transform3d& X_b, double tolerance);

}  // namespace jist

// A cheap exact test for the arm's most frequent narrow-phase queries: capsule and cylinder
// links. The SDA10F's and the iiwa's links are capsules and cylinders; two links a joint or two
// apart keep their bounding spheres and boxes overlapping over much of the joint range, so each
// check would run FCL's iterative GJK on them to learn they are apart. A capsule is
// the set of points within its radius of a segment, and a cylinder lies inside the capsule of
// its axis and radius, so the distance between the two segments, in closed form, settles these
// pairs for a small fraction of GJK's cost.
//
// Exactness: a pair is declared apart only when the segments' distance exceeds the radii by
// `margin`. FCL's GJK reports a collision only when its simplex holds the origin or comes
// within its tolerance of it, and the simplex lies inside the shapes' Minkowski difference, so
// shapes this far apart (margin above the tolerance) never collide for FCL either.
#pragma once

#include <algorithm>
#include <cmath>

#include <fcl/fcl.h>

#include "common/pose.h"

namespace jist {

/// A segment along its frame's z axis, from -half to +half, and a radius around it.
struct LocalSegment {
  double half = 0;
  double radius = 0;
  bool valid = false;  ///< false for shapes that are not a capsule or a cylinder
};

/// A capsule's or cylinder's axis segment and radius, as FCL holds them (along its z axis).
inline LocalSegment SegmentOf(const fcl::CollisionGeometryd& shape) {
  if (shape.getNodeType() == fcl::GEOM_CAPSULE) {
    const auto& capsule = static_cast<const fcl::Capsuled&>(shape);
    return {0.5 * capsule.lz, capsule.radius, true};
  }
  if (shape.getNodeType() == fcl::GEOM_CYLINDER) {
    const auto& cylinder = static_cast<const fcl::Cylinderd&>(shape);
    return {0.5 * cylinder.lz, cylinder.radius, true};
  }
  return {};
}

/// The shortest distance between segments centre_a + s axis_a (|s| <= half_a) and centre_b +
/// t axis_b (|t| <= half_b), axes of unit length: the unconstrained closest pair, clamped to
/// the first segment, the second's parameter from it, clamped, and the first's again from that
/// (for segments this reaches the minimum; Ericson, Real-Time Collision Detection, 5.1.9).
inline double SegmentDistance(const Vec3& centre_a, const Vec3& axis_a, double half_a,
                              const Vec3& centre_b, const Vec3& axis_b, double half_b) {
  const Vec3 r = centre_a - centre_b;
  const double b = axis_a.dot(axis_b);
  const double c = axis_a.dot(r);
  const double f = axis_b.dot(r);
  const double denom = 1 - b * b;  // 0 for parallel axes: any s is as good
  double s = denom > 1e-12 ? std::clamp((b * f - c) / denom, -half_a, half_a) : 0.0;
  double t = f + s * b;
  if (t < -half_b || t > half_b) {
    t = std::clamp(t, -half_b, half_b);
    s = std::clamp(t * b - c, -half_a, half_a);
  }
  return (r + s * axis_a - t * axis_b).norm();
}

/// True when the two shapes are certainly more than `margin` apart (see the top).
inline bool SegmentsApart(const LocalSegment& a, const fcl::Transform3d& X_a,
                          const LocalSegment& b, const fcl::Transform3d& X_b, double margin) {
  if (!a.valid || !b.valid) return false;
  const double d = SegmentDistance(X_a.translation(), X_a.linear().col(2), a.half,
                                   X_b.translation(), X_b.linear().col(2), b.half);
  return d > a.radius + b.radius + margin;
}

/// True when the segment of a capsule or cylinder passes through the box (centred in its
/// frame, half extents `half`) shrunk by `depth` on every side: then the shape reaches at least
/// that deep into the box, a certain collision for FCL's GJK when `depth` is well above its
/// tolerance. The free-flying checks of the A* count every colliding pose along an edge, and
/// a held cylinder or the suction cup inside a shelf board would be a GJK run each (Liang-Barsky
/// clipping of the segment against the box's slabs: a few operations per axis).
inline bool SegmentInsideBox(const LocalSegment& segment, const fcl::Transform3d& X_s,
                             const Vec3& half, const fcl::Transform3d& X_box, double depth) {
  if (!segment.valid) return false;
  const Mat3 R_T = X_box.linear().transpose();
  const Vec3 c = R_T * (X_s.translation() - X_box.translation());
  const Vec3 a = R_T * X_s.linear().col(2);
  double lo = -segment.half, hi = segment.half;
  for (int k = 0; k < 3; ++k) {
    const double h = half[k] - depth;
    if (h <= 0) return false;
    if (std::abs(a[k]) < 1e-12) {
      if (std::abs(c[k]) >= h) return false;
      continue;
    }
    double t0 = (-h - c[k]) / a[k], t1 = (h - c[k]) / a[k];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  return true;
}

}  // namespace jist

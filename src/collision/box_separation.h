// A cheap exact test between the narrow phase and the bounding spheres: two oriented boxes
// (each geom's local bounding box, posed in the world) that a separating axis divides cannot
// touch, so their geoms need no GJK. The spheres of long links overlap long before the links
// do, so many of the pairs the spheres pass are apart, and this test settles them for a small
// fraction of an FCL query's cost.
#pragma once

#include <cmath>

#include <fcl/fcl.h>

#include "common/pose.h"

namespace jist {

/// A box in the geom's frame: centre and half extents (an FCL shape's local AABB).
struct LocalBox {
  Vec3 centre = Vec3::Zero();
  Vec3 half = Vec3::Zero();
  bool bounded = false;  ///< false for half-spaces: never separated by this test
};

/// Gottschalk's separating-axis test of two oriented boxes (the 3 + 3 face normals and the 9
/// edge-pair axes); true when an axis separates them. A small slack on the rotation terms
/// keeps near-parallel edge axes from separating boxes that touch.
inline bool BoxesSeparated(const LocalBox& a, const fcl::Transform3d& X_a, const LocalBox& b,
                           const fcl::Transform3d& X_b) {
  if (!a.bounded || !b.bounded) return false;
  const Mat3 R = X_a.linear().transpose() * X_b.linear();
  const Vec3 t = X_a.linear().transpose() * (X_b * b.centre - X_a * a.centre);
  const Mat3 AR = R.cwiseAbs().array() + 1e-9;
  const Vec3& ha = a.half;
  const Vec3& hb = b.half;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(t[i]) > ha[i] + AR.row(i).dot(hb)) return true;
  }
  for (int j = 0; j < 3; ++j) {
    if (std::abs(t.dot(R.col(j))) > hb[j] + AR.col(j).dot(ha)) return true;
  }
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ha[i1] * AR(i2, j) + ha[i2] * AR(i1, j);
      const double rb = hb[j1] * AR(i, j2) + hb[j2] * AR(i, j1);
      if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb) return true;
    }
  }
  return false;
}

/// The local box of an FCL shape made by MakeFclShape (which computes its local AABB).
inline LocalBox LocalBoxOf(const fcl::CollisionGeometryd& shape) {
  LocalBox box;
  if (shape.getNodeType() == fcl::GEOM_HALFSPACE || shape.getNodeType() == fcl::GEOM_PLANE) {
    return box;
  }
  box.centre = shape.aabb_local.center();
  box.half = 0.5 * (shape.aabb_local.max_ - shape.aabb_local.min_);
  box.bounded = box.half.allFinite() && box.centre.allFinite();
  return box;
}

}  // namespace jist

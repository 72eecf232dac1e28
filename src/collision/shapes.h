// FCL shapes built from MuJoCo geoms, and the pose conversions between the two.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <fcl/fcl.h>
#include <mujoco/mujoco.h>

#include "common/pose.h"

namespace jist {

using FclShape = std::shared_ptr<const fcl::CollisionGeometryd>;

/// The FCL shape of a MuJoCo collision geom, in the geom's own frame: sphere, capsule,
/// cylinder, box, ellipsoid, plane (a half-space below z = 0, as MuJoCo's one-sided plane) and
/// mesh (its convex hull, as MuJoCo collides meshes), with its local AABB computed
/// (aabb_local). Throws InputError for other types.
FclShape MakeFclShape(const mjModel* m, int geom);

/// A convex FCL shape from a convex polyhedron's vertices and outward triangles, with its local
/// AABB computed. Every vertex must be on some triangle (FCL refuses others).
FclShape MakeFclConvex(const std::vector<Vec3>& vertices,
                       const std::vector<std::array<int, 3>>& triangles);

/// FCL transform from a MuJoCo position and row-major rotation matrix.
inline fcl::Transform3d FclTransform(const double pos[3], const double mat9[9]) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.linear() << mat9[0], mat9[1], mat9[2], mat9[3], mat9[4], mat9[5], mat9[6], mat9[7], mat9[8];
  X.translation() << pos[0], pos[1], pos[2];
  return X;
}

/// FCL transform from a pose.
inline fcl::Transform3d FclTransform(const Transform& X) {
  fcl::Transform3d out = fcl::Transform3d::Identity();
  out.linear() = X.linear();
  out.translation() = X.translation();
  return out;
}

}  // namespace jist

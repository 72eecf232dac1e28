// Objects on a support surface: the target and the clutter. Upright boxes and cylinders, the
// everyday shapes of the paper's scenes (cans, bottles, boxes).
#pragma once

#include <string>
#include <vector>

#include "common/pose.h"

namespace jist {

enum class ShapeKind { kBox, kCylinder };

/// "box" or "cylinder".
const char* ShapeKindName(ShapeKind kind);
/// Parses "box" or "cylinder"; throws InputError naming `field` otherwise.
ShapeKind ParseShapeKind(const std::string& name, const std::string& field);

struct ObjectShape {
  ShapeKind kind = ShapeKind::kBox;
  /// Box: half extents (x, y, z). Cylinder: (radius, radius, half height), axis along z.
  Vec3 half_size = Vec3(0.025, 0.025, 0.06);
  double height() const { return 2 * half_size.z(); }
};

/// An object standing upright on a support: its pose is its centre, z up, turned by yaw.
struct SceneObject {
  std::string name;      ///< MuJoCo body name ("target", "clutter_3", ...)
  std::string label;     ///< what it is ("soda can", "tea box", ...)
  ObjectShape shape;
  Transform X_WO = Transform::Identity();
  double mass = 0.2;     ///< kg
  Vec3 rgb = Vec3(0.5, 0.5, 0.5);
};

/// Smallest horizontal gap between the footprints of two upright objects (negative when they
/// overlap). Exact for cylinder-cylinder; for boxes, exact between their rotated rectangles.
double FootprintGap(const SceneObject& a, const SceneObject& b);

/// Horizontal distance from a point to an object's footprint (0 inside).
double FootprintDistance(const SceneObject& o, const Eigen::Vector2d& p);

/// The bodies of the objects as an MJCF part (free joints, so physics can push and lift them).
std::string ObjectsMjcf(const std::vector<SceneObject>& objects);

}  // namespace jist

// Objects on a support surface: the target and the clutter. Upright boxes and cylinders, the
// everyday shapes of the paper's scenes (cans, bottles, boxes), and meshes standing on their
// resting face.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/pose.h"
#include "scene/mesh_shape.h"

namespace jist {

enum class ShapeKind { kBox, kCylinder, kMesh };

/// "box", "cylinder" or "mesh".
const char* ShapeKindName(ShapeKind kind);
/// Parses "box", "cylinder" or "mesh"; throws InputError naming `field` otherwise.
ShapeKind ParseShapeKind(const std::string& name, const std::string& field);

struct ObjectShape {
  ShapeKind kind = ShapeKind::kBox;
  /// Box: half extents (x, y, z). Cylinder: (radius, radius, half height), axis along z.
  /// Mesh: half extents of its hull's bounding box in the object frame (scene/mesh_shape.h).
  Vec3 half_size = Vec3(0.025, 0.025, 0.06);
  std::shared_ptr<const MeshShape> mesh;  ///< kMesh only
  double height() const { return 2 * half_size.z(); }
  /// "box 0.05 x 0.06 x 0.12 m", "cylinder 0.06 m across, 0.14 m high", "mesh mug.obj ...".
  std::string Describe() const;
};

/// A mesh object's shape (its footprint is its bounding box's, turned with the object).
ObjectShape MeshObjectShape(std::shared_ptr<const MeshShape> mesh);

/// An object standing upright on a support: its pose is its centre, z up, turned by yaw.
struct SceneObject {
  std::string name;      ///< MuJoCo body name ("target", "clutter_3", ...)
  std::string label;     ///< what it is ("soda can", "tea box", ...)
  ObjectShape shape;
  Transform X_WO = Transform::Identity();
  double mass = 0.2;     ///< kg
  Vec3 rgb = Vec3(0.5, 0.5, 0.5);
};

/// A kind of object a scene file asks the generator for: its shape at a fixed size.
struct ObjectPrototype {
  std::string label;
  ObjectShape shape;
  double mass = 0.3;  ///< kg
};

/// Smallest horizontal gap between the footprints of two objects resting on a support
/// (negative when they overlap). Exact for cylinder-cylinder; for boxes, exact between their
/// rotated rectangles; a mesh counts as its bounding box, or, set down on another of its
/// faces, as the rectangle around its hull seen from above (conservative footprints).
double FootprintGap(const SceneObject& a, const SceneObject& b);

/// The shape's support in direction `d` (its object frame): the largest d . p over its points
/// (a mesh's hull vertices).
double ShapeSupport(const ObjectShape& shape, const Vec3& d);

/// Horizontal distance from a point to an object's footprint (0 inside).
double FootprintDistance(const SceneObject& o, const Eigen::Vector2d& p);

/// The bodies of the objects as an MJCF part (free joints, so physics can push and lift them).
std::string ObjectsMjcf(const std::vector<SceneObject>& objects);

}  // namespace jist

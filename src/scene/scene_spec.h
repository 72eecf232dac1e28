// A scene as data: an MJCF file with the static geometry and a JSON description of where the
// robot stands, where objects may stand, where the target goes and how dense the clutter is.
// Users add a scene by writing these two files (scenes/README.md documents the format).
#pragma once

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/pose.h"
#include "scene/objects.h"

namespace jist {

/// An axis-aligned rectangle on a horizontal surface (world frame).
struct SurfaceRegion {
  std::string surface;  ///< name of the surface (a key of SceneSpec::surfaces)
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d half_size = Eigen::Vector2d::Zero();
  bool Contains(const Eigen::Vector2d& p) const {
    return ((p - centre).cwiseAbs().array() <= half_size.array() + 1e-9).all();
  }
};

/// A horizontal surface objects stand on: a table top, a bin floor.
struct Surface {
  std::string name;
  double z = 0;                ///< height of the surface
  SurfaceRegion extent;        ///< where an object's footprint may lie
  double max_height = 1.0;     ///< tallest object that fits (a bin's inner height)
};

/// Where a robot stands in this scene and how it starts.
struct RobotPlacement {
  Vec3 base = Vec3::Zero();    ///< robot base frame position in the world
  double yaw = 0;              ///< rotation of the base about z (rad)
  /// Height of a pedestal box under the base (0: none), standing on the floor.
  double pedestal_height = 0;
  Eigen::Vector2d pedestal_half_size = Eigen::Vector2d(0.15, 0.15);
  /// Joint values of the start state, overriding the robot's home (by joint name).
  std::map<std::string, double> start_joints;
};

struct SceneCamera {
  Vec3 lookat = Vec3::Zero();
  double distance = 2.0;
  double azimuth = 150;    ///< degrees
  double elevation = -25;  ///< degrees
};

/// A named fixed camera of the composed scene (MJCF <camera name>), looking as a SceneCamera.
struct SceneView {
  std::string name;
  SceneCamera camera;
};

struct SceneSpec {
  std::string id;                       ///< "table", or the file stem
  std::filesystem::path file;           ///< the JSON file
  std::filesystem::path mjcf;           ///< the static geometry
  /// The static geometry's MJCF text when it is generated (a scene family), else empty: the
  /// text of `mjcf`.
  std::string mjcf_text;
  std::string title;
  std::map<std::string, Surface> surfaces;
  SurfaceRegion target;                 ///< the target's centre is drawn from here
  double target_yaw = M_PI / 4;         ///< the target's yaw is drawn from [-this, this]
  /// The target is one of these, drawn uniformly; empty: a box or a cylinder of the sizes every
  /// end effector grasps (scene/clutter.h).
  std::vector<ObjectPrototype> target_shapes;
  SurfaceRegion clutter;                ///< clutter objects stand here
  /// Clutter objects are drawn uniformly from these; empty: everyday objects (cans, bottles,
  /// boxes) at 0.9-1.1 of their usual sizes.
  std::vector<ObjectPrototype> clutter_shapes;
  int clutter_count = 10;               ///< default number of clutter objects
  double clearance = 0.05;              ///< default gap left around the target (m)
  /// Unit vector (xy) from the target toward the robot: "in front of the target".
  Eigen::Vector2d front = Eigen::Vector2d(-1, 0);
  /// Half-width of the approach corridor from the target toward the robot that clutter keeps
  /// `clearance` away from (0: none), so the end effector always has a way in.
  double corridor_half_width = 0;
  /// How far the corridor reaches past the target's centre (room for fingers that wrap it).
  double corridor_beyond = 0.08;
  /// Gap clutter keeps from the corridor (the clearance applies around the target).
  double corridor_clearance = 0.01;
  /// Clutter yaw: uniform in [-pi, pi] when negative, else axis-aligned (0 or pi/2) plus a
  /// uniform jitter of this half-range (objects on a shelf stand square to it).
  double clutter_yaw = -1;
  SurfaceRegion place;                  ///< where a place task puts the held object
  /// By robot id; "default" for any other. A robot with neither is placed by the rule of
  /// scene/robot_placement.h.
  std::map<std::string, RobotPlacement> robots;
  std::vector<SceneObject> fixed_objects;        ///< objects given explicitly in the file
  SceneCamera camera;  ///< the view renders of this scene use by default
  std::vector<SceneView> views;  ///< the file's "views" (empty: SceneViews' defaults)

  /// The placement for a robot id: its own entry, else "default", else nullptr.
  const RobotPlacement* FindPlacement(const std::string& robot_id) const;
};

/// Scenes shipped in <data>/scenes (by JSON file stem), sorted.
std::vector<std::string> SceneIds();

/// Bounds of a scene's clutter: more objects than this do not fit any support a scene file can
/// describe without the generator searching for a very long time, and a gap around the target
/// wider than this leaves no clutter region.
inline constexpr int kMaxClutterObjects = 64;
inline constexpr double kMaxClearance = 0.5;  ///< m
/// Every position and extent in a scene file lies within this many metres of the origin: a
/// robot's workspace is a few metres across, and larger numbers are typing errors.
inline constexpr double kMaxSceneCoordinate = 100;
/// Objects (boxes, cylinders, meshes) measure 5 mm to 2 m along their largest extent and weigh
/// up to 100 kg: what a robot hand can pick.
inline constexpr double kMinObjectExtent = 0.005;  ///< m
inline constexpr double kMaxObjectExtent = 2.0;    ///< m
inline constexpr double kMaxObjectMass = 100;      ///< kg

/// The scene's named cameras: the file's "views", else two from different sides of its default
/// view: "view_main" (that view) and "view_side" (60 degrees around it, 20 degrees higher).
std::vector<SceneView> SceneViews(const SceneSpec& spec);

/// Reads a scene by id ("table", "shelf"), by path to its JSON file, or generates the scene of
/// a family ("family:cubbies", scene/families.h) with its dimensions drawn by `seed`. Every
/// field is checked: a missing or malformed field is an InputError naming the file, the field
/// and what is expected; an unknown id lists the valid ones.
SceneSpec LoadSceneSpec(const std::string& id_or_path, uint64_t seed = 0);

/// The MJCF text of the scene's static geometry.
std::string SceneMjcfText(const SceneSpec& spec);

}  // namespace jist

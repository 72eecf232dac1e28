// A composed world: robot + end effector + environment + objects, as one MJCF model with a
// keyframe "start" holding the full initial state and the target's body named "target".
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "model/compose.h"
#include "scene/clutter.h"
#include "scene/scene_spec.h"

namespace jist {

struct SceneRequest {
  std::string robot = "iiwa14";
  std::string gripper = "reflex";
  std::string arm;             ///< empty: the robot's default arm
  std::string flange;          ///< an imported robot's flange site or body (empty: found)
  std::string scene = "table"; ///< scene id or path to its JSON file
  uint64_t seed = 1;
  int objects = -1;            ///< clutter objects; -1: the scene's default
  double clearance = -1;       ///< gap left around the target (m); -1: the scene's default
  /// Which draw of the clutter for this seed (0: the first). Problem set-up draws again when
  /// a draw leaves no goal reachable without collision.
  int redraw = 0;
  /// Overrides of the start state (joint name -> qpos values), e.g. the post-grasp state of a
  /// place task with the object in the hand.
  std::map<std::string, std::vector<double>> start_qpos;
};

/// Throws InputError for an objects count outside 0 .. kMaxClutterObjects or a clearance
/// outside 0 .. kMaxClearance (m), or not a number; -1 stands for the scene's own value.
void CheckSceneRequest(const SceneRequest& request);

struct Scene {
  SceneRequest request;
  SceneSpec spec;
  ComposedModel composed;           ///< keyframes "home" and "start"
  std::vector<SceneObject> objects; ///< objects[0] is the target
  int clutter_requested = 0;
  int clutter_placed = 0;
  Transform X_WB = Transform::Identity();  ///< the robot base in the world
  std::vector<std::string> notes;   ///< things the user should know (fewer objects fit, ...)

  const SceneObject& target() const { return objects.front(); }
};

/// Builds the scene. The same request gives the same file. Throws InputError for bad scene
/// files, a robot placed inside the environment, or a start state in collision (naming the
/// bodies that touch).
Scene BuildScene(const SceneRequest& request);

/// Composes a scene from its parts once more with a different start state (the post-grasp
/// state of a place task), keeping the objects. Checks the new start like BuildScene.
Scene RebuildWithStart(const Scene& scene,
                       const std::map<std::string, std::vector<double>>& start_qpos);

}  // namespace jist

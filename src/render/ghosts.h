// Ghost copies of a composed robot's end effector, e.g. at candidate grasp poses.
#pragma once

#include <array>
#include <vector>

#include "model/robot_model.h"
#include "render/renderer.h"

namespace jist {

/// Which frame of the end effector the ghost poses place.
enum class GripperFrame {
  kTcp,    ///< the tool-centre-point site "tcp" (grasps X_OG are usually given for it)
  kMount,  ///< the mounting frame (body "gripper_mount", on the flange)
};

/// A GhostSet of the end effector's bodies (RobotModel::BodyIsGripper), one semi-transparent
/// copy per pose of `frame` in the world. The copies show the gripper's current finger
/// opening (render with the gripper open to show open grasps).
GhostSet GripperGhosts(const RobotModel& model, std::vector<Transform> X_W_frame,
                       GripperFrame frame = GripperFrame::kTcp,
                       std::array<float, 4> rgba = {0.25f, 0.85f, 0.35f, 0.35f});

}  // namespace jist

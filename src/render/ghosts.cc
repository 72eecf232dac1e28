#include "render/ghosts.h"

namespace jist {

GhostSet GripperGhosts(const RobotModel& model, std::vector<Transform> X_W_frame,
                       GripperFrame frame, std::array<float, 4> rgba) {
  GhostSet ghost;
  for (int body = 0; body < model.mj()->nbody; ++body) {
    if (model.BodyIsGripper(body)) ghost.bodies.push_back(body);
  }
  if (frame == GripperFrame::kTcp) {
    ghost.frame_site = model.tcp_site();
  } else {
    ghost.frame_body = model.gripper_mount_body();
  }
  ghost.X_WF = std::move(X_W_frame);
  ghost.rgba = rgba;
  return ghost;
}

}  // namespace jist

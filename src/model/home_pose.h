// A start pose free of self-collision for a robot imported without one: the file's pose when
// it is free, else the first free pose of a seeded search at growing distances from it. Used
// by the imports of plain-MuJoCo robot files and of URDF descriptions.
#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace jist {

struct HomePoseSearch {
  bool changed = false;   ///< the given pose was in self-collision and was replaced
  double radius = 0;      ///< rad: the search radius at which a free pose was found
  std::string collision;  ///< e.g. "body 'a' into body 'b' (3.1 mm)": what the given pose hit
};

/// Replaces `qpos` (nq values) by a pose free of self-collision when it is not, moving only
/// `joints` (hinge and slide joint ids) by up to pi, clamped to their ranges. Body pairs that
/// touch in nearly every configuration (a link and its housing) do not count. `origin` and
/// `pose` ("keyframe 'home'") name it in messages. Throws InputError when no free pose lies
/// within pi.
HomePoseSearch MakeHomeCollisionFree(const mjModel* m, const std::vector<int>& joints,
                                     std::vector<double>* qpos, const std::string& origin,
                                     const std::string& pose);

/// Joint values for a note: "[0.1052, -0.0698]" (4 significant digits).
std::string FormatJointValues(const std::vector<double>& q);

}  // namespace jist

// Body pairs of a model that touch by construction (a link and the housing it turns in), found
// by sampling: neither MuJoCo nor the planner's collision checker should report them.
#pragma once

#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "common/rng.h"

namespace jist {

/// Body pairs (lower id first, ascending) in penetrating contact in at least `fraction` of
/// `samples` configurations drawn from `rng`: every hinge and slide joint uniform in its range
/// ([-pi, pi] when unlimited), every other qpos at qpos0.
std::vector<std::pair<int, int>> AlwaysTouchingBodies(const mjModel* m, int samples,
                                                      double fraction, Rng& rng);

}  // namespace jist

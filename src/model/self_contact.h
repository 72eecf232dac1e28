// Body pairs of a model that touch by construction (a link and the housing it turns in), found
// by sampling: neither MuJoCo nor the planner's collision checker should report them.
#pragma once

#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "common/rng.h"
#include "model/mujoco_load.h"

namespace jist {

/// Geoms closer than this touch. MuJoCo's narrow phase and the planner's (FCL) disagree by
/// less, so a pose in which no geoms touch is free for both, and a pair touching by construction
/// (a link resting flat on its base) is found even where MuJoCo puts it at exactly 0.
inline constexpr double kTouchDistance = 1e-4;  // m

/// A copy of `m` whose collision step also reports geom pairs up to kTouchDistance apart
/// (every geom's margin set to it); a contact touches when its dist < kTouchDistance.
MjModelPtr WithTouchMargin(const mjModel* m);

/// Body pairs (lower id first, ascending) touching (closer than kTouchDistance) in at least `fraction` of
/// `samples` configurations drawn from `rng`: every hinge and slide joint uniform in its range
/// ([-pi, pi] when unlimited), every other qpos at qpos0.
std::vector<std::pair<int, int>> AlwaysTouchingBodies(const mjModel* m, int samples,
                                                      double fraction, Rng& rng);

}  // namespace jist

// Scene families after MotionBenchMaker: a bookshelf with boards and side panels, a row of
// narrow cubbies, a deep shelf, a cage on a table and a table under an overhead board. A
// family scene is `--scene family:NAME`; its dimensions are drawn from the family's
// documented ranges (scenes/README.md) by the trial's seed, so every seed is another piece of
// furniture, and the same seed the same one. No family scene names a robot: every robot is
// placed by the rule of scene/robot_placement.h.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene_spec.h"

namespace jist {

/// The prefix that marks a family scene.
inline constexpr const char* kFamilyPrefix = "family:";

/// bookshelf, cubbies, deep_shelf, cage, table_overhead.
std::vector<std::string> SceneFamilyNames();

/// True for "family:..." scene names.
bool IsFamilyScene(const std::string& id);

/// The scene of "family:NAME" for a seed: its static geometry as MJCF text (spec.mjcf_text)
/// and its description. Throws InputError for an unknown family, listing the valid ones.
SceneSpec FamilySceneSpec(const std::string& id, uint64_t seed);

}  // namespace jist

// A testbed request as JSON: how the Python package (and any other caller that speaks JSON)
// states what to compose, plan and execute. Every field is optional; an unknown field, a value
// of the wrong type or out of range is an InputError naming the field, the value and what is
// allowed (the nearest field name for a misspelt one).
//
//   {"robot": "iiwa14", "gripper": "reflex", "arm": "", "scene": "shelf", "seed": 1,
//    "task": "pick", "objects": -1, "clearance": -1, "planner": "jist",
//    "settings": {"kappa": 20}, "time": 10, "iterations": 0, "first_solution": false,
//    "paper_goal_test": false, "roadmap_vertices": 25000, "cache_dir": "", "execute": true,
//    "video": "", "frames_dir": "", "width": 640, "height": 480, "verbose": false}
#pragma once

#include <string>

#include "testbed/trial.h"

namespace jist {

/// The request of a JSON object (text). `time` is the planning time in seconds, 0 for none.
TrialRequest TrialRequestFromJson(const std::string& text);

}  // namespace jist

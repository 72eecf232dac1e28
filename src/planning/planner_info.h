// What every planner is, independent of any one planner: its name, its description, its solve
// function, and the settings it takes as `--set name=value` strings.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "common/rng.h"
#include "planning/plan_result.h"
#include "planning/planning_problem.h"
#include "planning/termination.h"

namespace jist {

/// Settings overrides as "name" -> "value" strings (from `--set name=value`); each planner
/// parses its own typed settings and rejects names it does not know, listing the valid ones.
using PlannerOptions = std::map<std::string, std::string>;

struct PlannerInfo {
  std::string name;         ///< "jist", "grasp-rrt", ...
  std::string description;  ///< one line for `jist plan --help`
  /// Solves the problem; creates its own per-call workspace.
  std::function<PlanResult(const PlanningProblem&, const PlannerOptions&, const Termination&,
                           Rng&)>
      solve;
  bool needs_roadmap = false;  ///< the problem must carry an end-effector roadmap
};

/// Helpers for planners parsing their options: the value of `name` as a number, with the
/// valid range in the error; every key must be consumed (Finish lists unknown ones).
class OptionReader {
 public:
  OptionReader(const PlannerOptions& options, std::string planner)
      : options_(options), planner_(std::move(planner)) {}
  double Number(const std::string& name, double fallback, double lo, double hi);
  int Integer(const std::string& name, int fallback, int lo, int hi);
  bool Flag(const std::string& name, bool fallback);
  /// Throws InputError if an option was not read, listing the ones this planner has.
  void Finish() const;

 private:
  const PlannerOptions& options_;
  std::string planner_;
  std::vector<std::string> known_;
};

}  // namespace jist

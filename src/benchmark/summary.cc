#include "benchmark/summary.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "common/check.h"

namespace jist::bench {
namespace {

using nlohmann::ordered_json;

ordered_json Mean(const std::vector<double>& v) {
  if (v.empty()) return nullptr;
  double sum = 0;
  for (double x : v) sum += x;
  return sum / double(v.size());
}

ordered_json Median(std::vector<double> v) {
  if (v.empty()) return nullptr;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

ordered_json Min(const std::vector<double>& v) {
  if (v.empty()) return nullptr;
  return *std::min_element(v.begin(), v.end());
}

ordered_json Max(const std::vector<double>& v) {
  if (v.empty()) return nullptr;
  return *std::max_element(v.begin(), v.end());
}

ordered_json Group(const BenchSuite& suite, const std::vector<const TrialRecord*>& rs) {
  const size_t k = suite.checkpoints.size();
  std::vector<int> solved_at(k, 0);
  std::vector<std::vector<double>> cost_at(k);
  std::vector<double> cost, iterations, config_checks, motion_checks, tree, clearance;
  std::vector<double> t_first, t_astar, t_tree, t_tree_first, t_total;
  std::map<std::string, int> statuses, executions, image_checks;
  int image_agree = 0;
  // The executor's margins, where it measured them (see ExecutionOutcome).
  std::vector<double> hold_slip, hold_turn, place_error, place_turn;
  auto margin = [](std::vector<double>& v, double x) {
    if (std::isfinite(x)) v.push_back(x);
  };
  int solved = 0, valid = 0, problem_errors = 0;
  for (const TrialRecord* r : rs) {
    ++statuses[r->status];
    if (r->status == kProblemErrorStatus) ++problem_errors;
    if (!r->execution.empty()) ++executions[r->execution];
    if (!r->image_check.empty()) {
      ++image_checks[r->image_check];
      // A verdict that could not see agrees with nothing.
      if (r->image_check != "not_visible" &&
          (r->image_check == "success") == (r->execution == "success")) {
        ++image_agree;
      }
    }
    margin(hold_slip, r->hold_slip);
    margin(hold_turn, r->hold_turn);
    margin(place_error, r->place_error);
    margin(place_turn, r->place_turn);
    for (size_t i = 0; i < k && i < r->checkpoint_costs.size(); ++i) {
      if (std::isfinite(r->checkpoint_costs[i])) {
        ++solved_at[i];
        cost_at[i].push_back(r->checkpoint_costs[i]);
      }
    }
    if (r->status == kProblemErrorStatus) continue;
    iterations.push_back(double(r->counters.iterations));
    config_checks.push_back(double(r->counters.configuration_checks));
    motion_checks.push_back(double(r->counters.motion_checks));
    tree.push_back(double(r->counters.tree_size));
    t_astar.push_back(r->counters.time_astar);
    t_tree.push_back(r->counters.time_tree);
    t_total.push_back(r->counters.time_total);
    if (!r->solved) continue;
    ++solved;
    if (r->valid) ++valid;
    cost.push_back(r->cost);
    if (std::isfinite(r->clearance)) clearance.push_back(r->clearance);
    t_first.push_back(r->time_to_first);
    t_tree_first.push_back(std::max(0.0, r->time_to_first - r->counters.time_astar));
  }
  const double n = double(rs.size());
  ordered_json g;
  g["trials"] = rs.size();
  g["solved"] = solved;
  g["success_rate"] = n > 0 ? solved / n : 0.0;
  g["valid_paths"] = valid;
  g["problem_errors"] = problem_errors;
  g["statuses"] = statuses;
  ordered_json success_at = ordered_json::array(), mean_cost_at = ordered_json::array();
  for (size_t i = 0; i < k; ++i) {
    success_at.push_back(n > 0 ? solved_at[i] / n : 0.0);
    mean_cost_at.push_back(Mean(cost_at[i]));
  }
  g["success_at"] = success_at;
  g["mean_cost_at"] = mean_cost_at;
  g["cost"] = {{"mean", Mean(cost)}, {"median", Median(cost)}, {"min", Min(cost)},
               {"max", Max(cost)}};
  g["mean_iterations"] = Mean(iterations);
  g["mean_configuration_checks"] = Mean(config_checks);
  g["mean_motion_checks"] = Mean(motion_checks);
  g["mean_tree_size"] = Mean(tree);
  g["clearance"] = {{"mean", Mean(clearance)}, {"min", Min(clearance)}};
  if (!executions.empty()) g["executions"] = executions;
  if (!image_checks.empty()) {
    int checked = 0;
    for (const auto& [verdict, count] : image_checks) checked += count;
    g["image_checks"] = image_checks;
    g["image_agreement"] = static_cast<double>(image_agree) / checked;
  }
  const std::pair<const char*, const std::vector<double>*> margins[] = {
      {"hold_slip", &hold_slip}, {"hold_turn", &hold_turn},
      {"place_error", &place_error}, {"place_turn", &place_turn}};
  for (const auto& [name, v] : margins) {
    if (!v->empty()) g[name] = {{"median", Median(*v)}, {"max", Max(*v)}};
  }
  g["measured"] = {{"time_to_first", {{"mean", Mean(t_first)}, {"median", Median(t_first)}}},
                   {"first_solution_breakdown",
                    {{"astar", Mean(t_astar)}, {"tree", Mean(t_tree_first)}}},
                   {"mean_time_astar", Mean(t_astar)},
                   {"mean_time_tree", Mean(t_tree)},
                   {"mean_time_total", Mean(t_total)}};
  return g;
}

}  // namespace

ordered_json Summarize(const BenchRecords& b) {
  const BenchSuite& s = b.suite;
  ordered_json j;
  j["format"] = kSummaryFormat;
  j["suite"] = s.name;
  j["fingerprint"] = b.fingerprint;
  // The suite's own fields, as records.json writes them.
  const ordered_json suite = SuiteToJson(s);
  for (const char* key : {"trials", "seed_base", "time_limit", "iteration_limit", "checkpoint_axis",
                          "checkpoints", "roadmap_vertices", "follow_up", "planners"}) {
    j[key] = suite.at(key);
  }
  j["records"] = b.records.size();
  j["deterministic_digest"] = DeterministicDigest(b.records);
  std::vector<std::vector<std::vector<const TrialRecord*>>> groups(
      s.setups.size(), std::vector<std::vector<const TrialRecord*>>(s.planners.size()));
  for (const TrialRecord& r : b.records) groups.at(r.setup_index).at(r.planner_index).push_back(&r);
  ordered_json setups = ordered_json::array();
  for (size_t i = 0; i < s.setups.size(); ++i) {
    const BenchSetup& setup = s.setups[i];
    ordered_json o;
    o["id"] = setup.id;
    o["robot"] = setup.robot;
    o["gripper"] = setup.gripper;
    o["scene"] = setup.scene;
    o["task"] = TaskName(setup.task);
    ordered_json planners = ordered_json::object();
    for (size_t p = 0; p < s.planners.size(); ++p) planners[s.planners[p]] = Group(s, groups[i][p]);
    o["planners"] = planners;
    setups.push_back(o);
  }
  j["setups"] = setups;
  return j;
}

void WriteSummary(const BenchRecords& records, const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "summary.json";
  std::ofstream out(path);
  if (!out) throw InputError(StrCat("--out: cannot write '", path.string(), "'"));
  out << Summarize(records).dump(2) << "\n";
  if (!out) throw InputError(StrCat("--out: cannot write '", path.string(), "'"));
}

}  // namespace jist::bench

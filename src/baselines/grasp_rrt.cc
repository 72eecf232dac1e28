#include "baselines/grasp_rrt.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "collision/checks.h"
#include "baselines/common.h"
#include "planning/path_tools.h"
#include "kinematics/disp.h"
#include "kinematics/forward.h"
#include "planning/kdtree.h"

namespace jist {
namespace {

// The tree: configurations, parents, the waypoints of each node's edge from its parent, and
// two nearest-neighbour indices (C-space, and DISP over the end effector's hull points).
class GraspRrt {
 public:
  GraspRrt(const PlanningProblem& problem, const GraspRrtSettings& settings,
           const Termination& termination, Rng& rng)
      : p_(problem), s_(settings), term_(termination), rng_(rng), robot_(*problem.robot),
        ws_(*problem.collision), n_(robot_.num_joints()),
        hull_dim_(3 * static_cast<int>(problem.hull().cols())), cspace_(n_),
        ee_(hull_dim_) {}

  PlanResult Run();

 private:
  int AddNode(int parent, const Eigen::Ref<const VecX>& q, const double* edge, int edge_count);
  bool GoalStep();
  void RandomStep();
  std::vector<VecX> PathTo(int node) const;
  Eigen::Map<const VecX> Q(int node) const {
    return {q_.data() + static_cast<size_t>(node) * n_, n_};
  }

  const PlanningProblem& p_;
  const GraspRrtSettings& s_;
  const Termination& term_;
  Rng& rng_;
  const RobotModel& robot_;
  CollisionWorkspace ws_;
  const int n_, hull_dim_;
  std::vector<double> q_, waypoints_;
  std::vector<int> parent_, edge_begin_, edge_count_, goal_of_node_;
  KdTree<EuclideanMetric> cspace_;
  KdTree<BlockMaxMetric> ee_;  // stacked hull points in the world: the metric is DISP
  std::unordered_set<uint64_t> tried_;  // (node, goal) pairs already steered
  std::vector<double> steer_, hull_;
  int solution_ = -1;
  uint64_t rejected_solutions_ = 0;
};

int GraspRrt::AddNode(int parent, const Eigen::Ref<const VecX>& q, const double* edge,
                      int edge_count) {
  const int id = static_cast<int>(parent_.size());
  q_.insert(q_.end(), q.data(), q.data() + n_);
  parent_.push_back(parent);
  edge_begin_.push_back(static_cast<int>(waypoints_.size() / n_));
  edge_count_.push_back(edge_count);
  waypoints_.insert(waypoints_.end(), edge, edge + static_cast<size_t>(edge_count) * n_);
  cspace_.Insert(q.data());
  const Transform X_WT = TcpPoseAt(robot_, ws_.kin, q);
  hull_.resize(hull_dim_);
  StackHullPoints(p_.hull(), X_WT, hull_.data());
  ee_.Insert(hull_.data());
  goal_of_node_.push_back(AcceptedGoal(p_, ws_, VecX(q)));
  if (goal_of_node_.back() >= 0 && solution_ < 0) {
    if (SolutionPathFree(p_, ws_, PathTo(id))) {
      solution_ = id;
    } else {
      ++rejected_solutions_;
    }
  }
  return id;
}

// A J+ steering step toward a random goal pose; false when no untried node was near it.
bool GraspRrt::GoalStep() {
  const int goal = static_cast<int>(rng_.UniformIndex(p_.goals.size()));
  hull_.resize(hull_dim_);
  StackHullPoints(p_.hull(), p_.goals[goal], hull_.data());
  std::vector<int> ids(s_.goal_neighbours);
  std::vector<double> dists(s_.goal_neighbours);
  const int found = ee_.Nearest(hull_.data(), s_.goal_neighbours, ids.data(), dists.data());
  int from = -1;
  for (int i = 0; i < found; ++i) {
    const uint64_t key = static_cast<uint64_t>(ids[i]) * p_.goals.size() + goal;
    if (tried_.insert(key).second) {
      from = ids[i];
      break;
    }
  }
  if (from < 0) return false;
  // Steer, then keep the collision-free prefix of the motion.
  VecX q = Q(from);
  steer_.clear();
  SteerToPose(robot_, ws_.kin, p_.goals[goal], s_.steering, q, &steer_);
  const int steps = static_cast<int>(steer_.size()) / n_;
  int free = 0;
  const double* previous = q_.data() + static_cast<size_t>(from) * n_;
  for (; free < steps; ++free) {
    const double* next = steer_.data() + static_cast<size_t>(free) * n_;
    if (!MotionFree(*p_.collision, ws_, Eigen::Map<const VecX>(previous, n_),
                    Eigen::Map<const VecX>(next, n_), s_.collision_resolution)) {
      break;
    }
    previous = next;
  }
  if (free > 0) {
    AddNode(from, Eigen::Map<const VecX>(steer_.data() + static_cast<size_t>(free - 1) * n_, n_),
            steer_.data(), free);
  }
  return true;
}

void GraspRrt::RandomStep() {
  const VecX target = RandomConfiguration(robot_, rng_);
  double d = 0;
  const int near = cspace_.NearestOne(target.data(), &d);
  if (d < 1e-12) return;
  const VecX from = Q(near);
  const VecX q = d > s_.step ? VecX(from + (target - from) * (s_.step / d)) : target;
  if (!MotionFree(*p_.collision, ws_, from, q, s_.collision_resolution)) return;
  AddNode(near, q, q.data(), 1);
}

std::vector<VecX> GraspRrt::PathTo(int node) const {
  std::vector<int> chain;
  for (int v = node; v >= 0; v = parent_[v]) chain.push_back(v);
  std::reverse(chain.begin(), chain.end());
  std::vector<VecX> path{p_.q_start};
  for (size_t c = 1; c < chain.size(); ++c) {
    const int v = chain[c];
    for (int w = 0; w < edge_count_[v]; ++w) {
      path.emplace_back(Eigen::Map<const VecX>(
          waypoints_.data() + static_cast<size_t>(edge_begin_[v] + w) * n_, n_));
    }
  }
  return path;
}

PlanResult GraspRrt::Run() {
  PlanResult result;
  if (!ProblemUsable(p_, ws_, &result)) return result;
  // The root.
  AddNode(-1, p_.q_start, nullptr, 0);
  uint64_t iteration = 0;
  while (solution_ < 0 && !term_.Done(iteration)) {
    ++iteration;
    if (rng_.Bernoulli(s_.goal_bias) && GoalStep()) continue;
    RandomStep();
  }
  if (solution_ >= 0) {
    result.path = PathTo(solution_);
    result.history.push_back({term_.Elapsed(), PathCost(p_, ws_.kin, result.path), iteration});
  }
  result.counters.tree_size = parent_.size();
  result.counters.rejected_solutions = rejected_solutions_;
  FinishResult(p_, term_, iteration, ws_, "no node reached a goal pose in time", &result);
  return result;
}

}  // namespace

PlanResult SolveGraspRrt(const PlanningProblem& problem, const GraspRrtSettings& settings,
                         const Termination& termination, Rng& rng) {
  return GraspRrt(problem, settings, termination, rng).Run();
}

namespace {

using S = GraspRrtSettings;

const SettingsSchema<GraspRrtSettings>& Schema() {
  static const SettingsSchema<GraspRrtSettings> schema("grasp-rrt", {
      {"goal_bias", &S::goal_bias, 0, 1, "probability of a J+ step toward a goal pose"},
      {"step", &S::step, 1e-3, 10, "largest C-space extension (rad, Euclidean)"},
      {"resolution", &S::collision_resolution, 1e-4, 0.5,
       "largest joint change between checked configurations (rad)"},
      {"goal_neighbours", &S::goal_neighbours, 1, 1000,
       "nearest nodes (DISP) considered per goal step"},
      {"steer_steps", Member(&S::steering, &SteeringSettings::max_steps), 1, 10000,
       "step limit of one J+ steering"},
      {"joint_step", Member(&S::steering, &SteeringSettings::max_joint_step), 1e-4, 1,
       "largest joint change per steering step (rad)"},
  });
  return schema;
}

}  // namespace

GraspRrtSettings ParseGraspRrtSettings(const PlannerOptions& options) {
  return Schema().Parse(options);
}

PlannerInfo GraspRrtPlannerInfo() {
  PlannerInfo info;
  info.name = "grasp-rrt";
  info.description =
      "Grasp-RRT (Vahrenkamp et al. 2012): RRT whose goal bias steers the DISP-nearest node "
      "toward a goal pose with J+ steering; first solution";
  Schema().Describe(&info);
  info.solve = [](const PlanningProblem& problem, const PlannerOptions& options,
                  const Termination& termination, Rng& rng) {
    return SolveGraspRrt(problem, ParseGraspRrtSettings(options), termination, rng);
  };
  return info;
}

}  // namespace jist

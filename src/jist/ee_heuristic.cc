#include "jist/ee_heuristic.h"

#include <algorithm>
#include <cmath>

#include "collision/checks.h"
#include "common/check.h"
#include "kinematics/disp.h"
#include "kinematics/forward.h"

namespace jist {

// The roadmap with goals and start attached, as MsmoAStar reads it; edge collisions are
// counted on first use and cached.
class EeHeuristic::Graph {
 public:
  Graph(EeHeuristic& h, const PlanningProblem& problem, CollisionWorkspace& ws, int stride)
      : h_(h), problem_(problem), ws_(ws), E_(h.roadmap_->num_edges()), stride_(stride) {}

  int num_vertices() const { return h_.num_vertices(); }

  template <class F>
  void ForEachEdge(int u, F&& f) const {
    const EeRoadmap& r = *h_.roadmap_;
    if (u < h_.V_) {
      for (int e = r.edge_begin(u); e < r.edge_end(u); ++e) f(r.edge_target(e), e);
    }
    for (int l : h_.out_links_[u]) f(h_.links_[l].to, E_ + l);
  }

  double EdgeCost(int, int, int edge) const {
    return edge < E_ ? h_.roadmap_->edge_cost(edge) : h_.LinkCost(edge - E_);
  }

  // Colliding poses along the edge from u to v: its interpolated poses after u, v included.
  int EdgeCollisions(int u, int v, int edge) {
    int& cached = h_.collisions_[edge];
    if (cached >= 0) return cached;
    const int steps = edge < E_ ? h_.roadmap_->edge_steps(edge) : h_.links_[edge - E_].steps;
    const int checked = (steps + stride_ - 1) / stride_;  // >= 1: the end is always checked
    const PoseInterpolation edge_poses(Pose(u), Pose(v));
    poses_.resize(checked);  // grows to the longest edge, then allocates no more
    for (int s = 1; s <= checked; ++s) poses_[s - 1] = h_.X_WB_ * edge_poses.At(double(s) / checked);
    const int count = GripperPosesColliding(*problem_.collision, ws_, poses_.data(), checked);
    // Each checked pose stands for steps / checked of them (rounded down, but one collision
    // stays one).
    cached = count == 0 ? 0 : std::max(1, count * steps / checked);
    return cached;
  }

  double Heuristic(int v) const {
    return DispStacked(h_.hull(v), h_.hull(h_.start_vertex()), h_.dim_ / 3);
  }

 private:
  Transform Pose(int v) const { return h_.pose(v); }

  EeHeuristic& h_;
  const PlanningProblem& problem_;
  CollisionWorkspace& ws_;
  int E_;
  int stride_;
  std::vector<Transform> poses_;  // scratch: an edge's poses in the world
};

const double* EeHeuristic::hull(int v) const {
  return v < V_ ? roadmap_->hull(v) : extra_hull_.data() + static_cast<size_t>(v - V_) * dim_;
}

Transform EeHeuristic::pose(int v) const {
  return v < V_ ? roadmap_->pose(v) : extra_pose_[v - V_];
}

double EeHeuristic::LinkCost(int l) {
  Link& link = links_[l];
  if (link.cost >= 0) return link.cost;
  const PoseInterpolation link_poses(pose(link.from), pose(link.to));
  double cost = 0;
  Transform previous = pose(link.from);
  for (int s = 1; s <= link.steps; ++s) {
    const Transform X = link_poses.At(double(s) / link.steps);
    cost += Disp(hull_T_, previous, X);
    previous = X;
  }
  link.cost = cost;
  links_[l ^ 1].cost = cost;  // links come in pairs, one per direction
  return cost;
}

Transform EeHeuristic::pose_world(int v) const {
  return X_WB_ * (v < V_ ? roadmap_->pose(v) : extra_pose_[v - V_]);
}

void EeHeuristic::Compute(const PlanningProblem& problem, CollisionWorkspace& ws,
                          const EeHeuristicSettings& settings, const std::vector<char>* goals) {
  JIST_DEMAND(problem.roadmap != nullptr, "JIST needs an end-effector roadmap");
  roadmap_ = problem.roadmap.get();
  X_WB_ = problem.X_WB;
  V_ = roadmap_->num_vertices();
  G_ = static_cast<int>(problem.goals.size());
  dim_ = roadmap_->dim();
  const Eigen::Matrix3Xd& hull_T = problem.hull();
  hull_T_ = hull_T;
  JIST_DEMAND(3 * hull_T.cols() == dim_, "the roadmap was built for another end effector");
  const Transform X_BW = X_WB_.inverse();

  // 1. The goals, the start and the goals' approach corridors as extra vertices, in the base
  // frame.
  extra_pose_.clear();
  for (const Transform& X_WG : problem.goals) extra_pose_.push_back(X_BW * X_WG);
  extra_pose_.push_back(X_BW * TcpPoseAt(*problem.robot, ws.kin, problem.q_start));
  for (const Transform& X_WG : problem.goals) {
    for (int step = 1; step <= settings.approach_steps; ++step) {
      Transform X = X_WG;
      X.translation() -= step * settings.approach_step * X_WG.linear().col(2);
      extra_pose_.push_back(X_BW * X);
    }
  }
  const int extras = static_cast<int>(extra_pose_.size());
  extra_hull_.resize(static_cast<size_t>(extras) * dim_);
  for (int i = 0; i < extras; ++i) {
    StackHullPoints(hull_T, extra_pose_[i], extra_hull_.data() + static_cast<size_t>(i) * dim_);
  }

  // 2. Each extra vertex joins its nearest roadmap vertices, and each corridor is a chain
  // from its goal (links both ways).
  const int k = settings.attach_neighbours > 0
                    ? settings.attach_neighbours
                    : std::max(1, static_cast<int>(std::ceil(std::log(double(V_)))));
  links_.clear();
  out_links_.assign(num_vertices(), {});
  std::vector<double> dists(k);
  const double resolution = roadmap_->settings().pose_resolution;
  // Costs are summed along the interpolated poses when the search first asks (LinkCost): of
  // the ~10 links per extra vertex it reads few, and summing them all up front would cost as
  // much as the search itself when a problem has many goals.
  auto link = [&](int a, int b) {
    const double direct = DispStacked(hull(a), hull(b), dim_ / 3);
    const int steps = std::max(1, static_cast<int>(std::ceil(direct / resolution)));
    out_links_[a].push_back(static_cast<int>(links_.size()));
    links_.push_back({a, b, -1.0, steps});
    out_links_[b].push_back(static_cast<int>(links_.size()));
    links_.push_back({b, a, -1.0, steps});
  };
  // A corridor pose's neighbours are searched with those of the pose before it in its chain
  // (its goal, or the pose one approach step nearer it) as hints: the same answer, found with a
  // bound that is tight from the start (the corridors are nine in ten of the queries).
  std::vector<int> nearest(static_cast<size_t>(extras) * k);
  std::vector<int> found(extras);
  for (int i = 0; i < extras; ++i) {
    const int v = V_ + i;
    int before = -1;
    if (i > G_) {
      const int c = i - G_ - 1;  // corridor pose c: goal c / steps, step c % steps + 1
      before = c % settings.approach_steps == 0 ? c / settings.approach_steps : i - 1;
    }
    int* row = nearest.data() + static_cast<size_t>(i) * k;
    found[i] = roadmap_->index().Nearest(
        hull(v), k, row, dists.data(),
        before < 0 ? nullptr : nearest.data() + static_cast<size_t>(before) * k,
        before < 0 ? 0 : found[before]);
    for (int j = 0; j < found[i]; ++j) link(v, row[j]);
  }
  for (int g = 0; g < G_; ++g) {
    int previous = goal_vertex(g);
    for (int step = 1; step <= settings.approach_steps; ++step) {
      const int v = V_ + G_ + 1 + g * settings.approach_steps + (step - 1);
      link(previous, v);
      previous = v;
    }
  }

  // 3. MSMO A* from every goal toward the start.
  collisions_.assign(roadmap_->num_edges() + links_.size(), -1);
  JIST_DEMAND(goals == nullptr || goals->size() == static_cast<size_t>(G_),
              "the goal flags are for another problem");
  source_goals_.clear();
  std::vector<int> sources;
  for (int g = 0; g < G_; ++g) {
    if (goals != nullptr && !(*goals)[g]) continue;
    source_goals_.push_back(g);
    sources.push_back(goal_vertex(g));
  }
  JIST_DEMAND(goals == nullptr || !sources.empty(), "the heuristic needs at least one goal");
  if (settings.check_stride < 1) {
    throw InputError(StrCat("heuristic check_stride: ", settings.check_stride,
                            " (allowed: 1 or more poses)"));
  }
  Graph graph(*this, problem, ws, settings.check_stride);
  result_ = MsmoAStar(graph, sources, start_vertex(), astar_, settings.max_expansions);

  // 4. Index the closed list for h and for GreedyEdges' nearest closed pose.
  closed_ids_ = astar_.closed_order;
  std::vector<double> points(closed_ids_.size() * dim_);
  for (size_t i = 0; i < closed_ids_.size(); ++i) {
    std::copy(hull(closed_ids_[i]), hull(closed_ids_[i]) + dim_, points.begin() + i * dim_);
  }
  closed_index_ = KdTree<BlockMaxMetric>(dim_);
  closed_index_.Build(points.data(), static_cast<int>(closed_ids_.size()));
}

double EeHeuristic::Value(const double* hull_base, int* nearest) const {
  constexpr int kCandidates = 4;
  int ids[kCandidates];
  double dists[kCandidates];
  const int found = closed_index_.Nearest(hull_base, kCandidates, ids, dists);
  if (found == 0) {
    if (nearest != nullptr) *nearest = -1;
    return DispStacked(hull_base, hull(start_vertex()), dim_ / 3);
  }
  if (nearest != nullptr) *nearest = closed_ids_[ids[0]];
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < found; ++i) best = std::min(best, g2(closed_ids_[ids[i]]) + dists[i]);
  return best;
}

}  // namespace jist

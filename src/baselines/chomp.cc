#include "baselines/chomp.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "collision/checks.h"
#include "baselines/signed_distance.h"
#include "planning/path_tools.h"
#include "kinematics/forward.h"

namespace jist {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Ratliff's obstacle cost of a clearance d (and its derivative): linear in penetration,
// quadratic within epsilon, zero beyond.
double ObstacleCost(double d, double epsilon, double* derivative) {
  if (d < 0) {
    *derivative = -1;
    return -d + 0.5 * epsilon;
  }
  if (d <= epsilon) {
    *derivative = (d - epsilon) / epsilon;
    return 0.5 * (d - epsilon) * (d - epsilon) / epsilon;
  }
  *derivative = 0;
  return 0;
}

class Chomp {
 public:
  Chomp(const PlanningProblem& problem, const ChompSettings& settings,
        const Termination& termination, Rng& rng)
      : p_(problem), s_(settings), term_(termination), rng_(rng), robot_(*problem.robot),
        model_(*problem.collision), ws_(model_), n_(robot_.num_joints()), N_(settings.waypoints),
        sdf_(model_), spheres_(MakeBodySpheres(model_)) {}

  PlanResult Run();

 private:
  void Prepare();
  bool NextGoal(GoalIkSolver& ik, VecX* q_goal);
  void Initialise(const VecX& q_goal, bool perturb);
  double Step(bool* near_obstacles);
  void SpherePositions(int t);
  VecX Waypoint(int t) const;
  bool TrajectoryFree();
  std::vector<VecX> Path() const;

  const PlanningProblem& p_;
  const ChompSettings& s_;
  const Termination& term_;
  Rng& rng_;
  const RobotModel& robot_;
  const CollisionModel& model_;
  CollisionWorkspace ws_;
  const int n_, N_;
  SceneSdf sdf_;
  std::vector<BodySphere> spheres_;
  MatX K_inv_;         // (N x N) inverse of the smoothness metric A^T A
  MatX L_inv_t_;       // (N x N) L^-T with A^T A = L L^T: L^-T z ~ N(0, K^-1)
  double perturbation_scale_ = 0;
  MatX xi_;            // (n x N) interior waypoints
  VecX q_goal_;
  std::vector<Vec3> positions_;  // sphere centres, (N + 2) x spheres
  uint64_t iteration_ = 0;
};

void Chomp::Prepare() {
  // K = A^T A for the finite-difference velocity matrix A ((N+1) x N): tridiagonal (2, -1).
  MatX K = MatX::Zero(N_, N_);
  for (int i = 0; i < N_; ++i) {
    K(i, i) = 2;
    if (i > 0) K(i, i - 1) = K(i - 1, i) = -1;
  }
  Eigen::LLT<MatX> llt(K);
  K_inv_ = llt.solve(MatX::Identity(N_, N_));
  L_inv_t_ = llt.matrixU().solve(MatX::Identity(N_, N_));  // U = L^T, so U^-1 = L^-T
  perturbation_scale_ = s_.perturbation / std::sqrt(K_inv_.diagonal().maxCoeff());
  positions_.assign(static_cast<size_t>(N_ + 2) * spheres_.size(), Vec3::Zero());
}

VecX Chomp::Waypoint(int t) const {
  if (t == 0) return p_.q_start;
  if (t == N_ + 1) return q_goal_;
  return xi_.col(t - 1);
}

// A goal configuration: a new IK solution while the solver has more to give, else one of
// those found, at random.
bool Chomp::NextGoal(GoalIkSolver& ik, VecX* q_goal) {
  while (!ik.Exhausted() && !term_.Done(iteration_)) {
    ++iteration_;
    if (auto solution = ik.Attempt(rng_)) {
      *q_goal = solution->q;
      return true;
    }
  }
  if (ik.solutions().empty()) return false;
  *q_goal = ik.solutions()[rng_.UniformIndex(ik.solutions().size())].q;
  return true;
}

// The straight joint-space line to the goal, plus (for restarts) a smooth random perturbation.
void Chomp::Initialise(const VecX& q_goal, bool perturb) {
  q_goal_ = q_goal;
  xi_.resize(n_, N_);
  for (int t = 0; t < N_; ++t) {
    xi_.col(t) = p_.q_start + (q_goal_ - p_.q_start) * (double(t + 1) / (N_ + 1));
  }
  if (perturb && s_.perturbation > 0) {
    MatX z(n_, N_);
    for (int i = 0; i < n_; ++i) {
      for (int t = 0; t < N_; ++t) z(i, t) = rng_.Normal();
    }
    xi_ += perturbation_scale_ * z * L_inv_t_.transpose();
  }
  for (int t = 0; t < N_; ++t) {
    xi_.col(t) = xi_.col(t).cwiseMax(robot_.lower()).cwiseMin(robot_.upper());
  }
}

// Sphere centres at waypoint t. Requires the kinematics of that waypoint in ws_.kin.
void Chomp::SpherePositions(int t) {
  const mjData* d = ws_.kin.data.get();
  const int tcp = robot_.tcp_site();
  const Transform X_WT = TransformFromPosMat(d->site_xpos + 3 * tcp, d->site_xmat + 9 * tcp);
  Vec3* out = positions_.data() + static_cast<size_t>(t) * spheres_.size();
  for (size_t u = 0; u < spheres_.size(); ++u) {
    const BodySphere& s = spheres_[u];
    if (s.attached) {
      const fcl::Transform3d& X_TA = model_.X_TA()[s.geom];
      out[u] = X_WT * (X_TA.linear() * s.centre_G + X_TA.translation());
    } else {
      const int g = model_.moving()[s.geom].mj_geom;
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * g);
      out[u] = Vec3(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]) +
               R * s.centre_G;
    }
  }
}

// One covariant gradient step; returns the objective before the step and whether any sphere
// was within epsilon of an obstacle.
double Chomp::Step(bool* near_obstacles) {
  const mjModel* m = robot_.mj();
  const size_t S = spheres_.size();
  for (int t = 0; t <= N_ + 1; ++t) {
    UpdateKinematics(robot_, ws_.kin, Waypoint(t));
    SpherePositions(t);
  }
  MatX grad_obstacle = MatX::Zero(n_, N_);
  double obstacle_cost = 0;
  *near_obstacles = false;
  const double v_min = 1e-3;  // m per waypoint: below this a sphere counts as not moving
  for (int t = 1; t <= N_; ++t) {
    bool jacobians = false;
    const VecX q = Waypoint(t);
    for (size_t u = 0; u < S; ++u) {
      const BodySphere& s = spheres_[u];
      const Vec3& x = positions_[t * S + u];
      // The scene's signed distance: the nearest static geom this sphere is tested against.
      double d = kInf;
      Vec3 grad = Vec3::Zero();
      for (int j : s.statics) {
        if (sdf_.LowerBound(j, x, s.radius) >= std::min(d, s_.epsilon)) continue;
        Vec3 g;
        const double dj = sdf_.Distance(j, x, s.radius, &g);
        if (dj < d) {
          d = dj;
          grad = g;
        }
      }
      if (!(d < s_.epsilon)) continue;
      *near_obstacles = true;
      double dc = 0;
      const double c = ObstacleCost(d, s_.epsilon, &dc);
      // Ratliff's functional gradient: the cost weighted by the sphere's speed, its gradient
      // projected orthogonal to the motion, minus the curvature term.
      const Vec3 xd = 0.5 * (positions_[(t + 1) * S + u] - positions_[(t - 1) * S + u]);
      const Vec3 xdd = positions_[(t + 1) * S + u] - 2 * x + positions_[(t - 1) * S + u];
      const double speed = xd.norm();
      Vec3 gx;
      if (speed > v_min) {
        const Vec3 xh = xd / speed;
        const Mat3 P = Mat3::Identity() - xh * xh.transpose();
        const Vec3 kappa = P * xdd / (speed * speed);
        gx = speed * (P * (dc * grad) - c * kappa);
        obstacle_cost += c * speed;
      } else {
        gx = v_min * dc * grad;
        obstacle_cost += c * v_min;
      }
      if (!jacobians) {
        UpdateKinematicsAndJacobians(robot_, ws_.kin, q);
        jacobians = true;
      }
      mj_jac(m, ws_.kin.data.get(), ws_.kin.jacp.data(), nullptr, x.data(), s.mj_body);
      for (int i = 0; i < n_; ++i) {
        grad_obstacle(i, t - 1) += ws_.kin.jacp.col(robot_.dof_adr()[i]).dot(gx);
      }
    }
  }
  // Smoothness: 1/2 sum |q_{t+1} - q_t|^2, gradient 2 q_t - q_{t-1} - q_{t+1}.
  MatX grad_smooth(n_, N_);
  double smooth_cost = 0;
  for (int t = 1; t <= N_; ++t) {
    grad_smooth.col(t - 1) = 2 * xi_.col(t - 1) - Waypoint(t - 1) - Waypoint(t + 1);
  }
  for (int t = 0; t <= N_; ++t) smooth_cost += 0.5 * (Waypoint(t + 1) - Waypoint(t)).squaredNorm();
  // The covariant step, clamped, then the joint limits.
  MatX step = -s_.learning_rate * (s_.smoothness * grad_smooth + s_.obstacle * grad_obstacle) * K_inv_;
  const double largest = step.cwiseAbs().maxCoeff();
  if (largest > s_.max_update) step *= s_.max_update / largest;
  xi_ += step;
  for (int t = 0; t < N_; ++t) {
    xi_.col(t) = xi_.col(t).cwiseMax(robot_.lower()).cwiseMin(robot_.upper());
  }
  return s_.smoothness * smooth_cost + s_.obstacle * obstacle_cost;
}

bool Chomp::TrajectoryFree() {
  for (int t = 0; t <= N_; ++t) {
    if (!MotionFree(model_, ws_, Waypoint(t), Waypoint(t + 1), s_.collision_resolution)) {
      return false;
    }
  }
  return true;
}

std::vector<VecX> Chomp::Path() const {
  std::vector<VecX> path;
  for (int t = 0; t <= N_ + 1; ++t) path.push_back(Waypoint(t));
  return path;
}

PlanResult Chomp::Run() {
  PlanResult result;
  if (!ProblemUsable(p_, ws_, &result)) return result;
  Prepare();
  GoalIkSolver ik(p_, ws_, s_.ik, rng_);
  double best = kInf;
  int restarts = 0;
  VecX q_goal;
  while (!term_.Done(iteration_)) {
    if (!NextGoal(ik, &q_goal)) continue;
    Initialise(q_goal, restarts > 0);
    ++restarts;
    double best_objective = kInf;
    int stalled = 0;
    for (int k = 0; k < s_.iterations && !term_.Done(iteration_); ++k) {
      ++iteration_;
      bool near = false;
      const double objective = Step(&near);
      if (!near || (k + 1) % s_.check_every == 0) {
        if (TrajectoryFree()) {
          std::vector<VecX> path = Path();
          if (!SolutionPathFree(p_, ws_, path)) {
            ++result.counters.rejected_solutions;
            continue;
          }
          const double cost = PathCost(p_, ws_.kin, path);
          if (cost < best) {
            best = cost;
            result.path = std::move(path);
            RecordImprovement(&result, term_.Elapsed(), cost, iteration_);
          }
        } else if (!near) {
          break;  // in collision with nothing near: the spheres cannot see what collides
        }
      }
      // Converged (or stuck): no progress on the objective for a while.
      if (objective < best_objective * (1 - 1e-4)) {
        best_objective = objective;
        stalled = 0;
      } else if (++stalled >= 2 * s_.check_every) {
        break;
      }
    }
  }
  result.counters.tree_size = static_cast<uint64_t>(restarts);
  FinishResult(p_, term_, iteration_, ws_,
               ik.solutions().empty() ? "no collision-free IK solution at any goal pose in time"
                                      : "no collision-free trajectory in time",
               &result);
  return result;
}

}  // namespace

PlanResult SolveChomp(const PlanningProblem& problem, const ChompSettings& settings,
                      const Termination& termination, Rng& rng) {
  return Chomp(problem, settings, termination, rng).Run();
}

namespace {

using S = ChompSettings;

const SettingsSchema<ChompSettings>& Schema() {
  static const SettingsSchema<ChompSettings> schema("chomp", {
      {"waypoints", &S::waypoints, 2, 1000, "interior configurations of the trajectory"},
      {"iterations", &S::iterations, 1, 1e6, "gradient steps per restart at most"},
      {"learning_rate", &S::learning_rate, 1e-6, 10, "step size (1/eta)"},
      {"smoothness", &S::smoothness, 0, 1e6, "weight of the smoothness term"},
      {"obstacle", &S::obstacle, 0, 1e6, "weight of the obstacle term"},
      {"epsilon", &S::epsilon, 1e-4, 1, "clearance below which obstacles cost (m)"},
      {"max_update", &S::max_update, 1e-4, 3, "largest joint change per step (rad)"},
      {"perturbation", &S::perturbation, 0, 10, "size of the restarts' random perturbation (rad)"},
      {"check_every", &S::check_every, 1, 100000,
       "steps between collision checks of the trajectory"},
      {"resolution", &S::collision_resolution, 1e-4, 0.5,
       "largest joint change between checked configurations (rad)"},
      {"ik_per_goal", Member(&S::ik, &GoalIkSettings::per_goal), 1, 100,
       "goal configurations kept per goal pose"},
      {"ik_attempts", Member(&S::ik, &GoalIkSettings::attempts), 1, 10000,
       "IK descents per goal pose"},
  });
  return schema;
}

}  // namespace

ChompSettings ParseChompSettings(const PlannerOptions& options) { return Schema().Parse(options); }

PlannerInfo ChompPlannerInfo() {
  PlannerInfo info;
  info.name = "chomp";
  info.description =
      "CHOMP-HMC (Ratliff et al. 2009): covariant trajectory optimisation (smoothness + "
      "signed-distance obstacle cost) toward IK goal configurations, randomised restarts; "
      "anytime";
  Schema().Describe(&info);
  info.solve = [](const PlanningProblem& problem, const PlannerOptions& options,
                  const Termination& termination, Rng& rng) {
    return SolveChomp(problem, ParseChompSettings(options), termination, rng);
  };
  return info;
}

}  // namespace jist

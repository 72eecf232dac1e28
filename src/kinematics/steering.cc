#include "kinematics/steering.h"

#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "kinematics/forward.h"

namespace jist {
namespace {

constexpr int kMaxJoints = 16;
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>;
using Step = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;

// Weighted pose error [dp; s * dw] from the current TCP pose to the target.
Eigen::Matrix<double, 6, 1> WeightedError(const Transform& X_WT, const Transform& X_target,
                                          double rotation_scale) {
  Eigen::Matrix<double, 6, 1> e = PoseError(X_WT, X_target);
  e.tail<3>() *= rotation_scale;
  return e;
}

}  // namespace

SteerResult SteerToPose(const RobotModel& model, Workspace& ws, const Transform& X_WT_target,
                        const SteeringSettings& s, VecX& q, std::vector<double>* waypoints,
                        std::vector<Transform>* waypoint_poses) {
  const int n = model.num_joints();
  JIST_DEMAND(n <= kMaxJoints, "steering supports up to ", kMaxJoints, " joints");
  JIST_DEMAND(s.damping > 0, "steering damping must be positive, not ", s.damping);
  Jacobian J(6, n);
  Step dq(n);
  SteerResult result;
  double error_5_steps_ago = std::numeric_limits<double>::infinity();

  for (int step = 0;; ++step) {
    UpdateKinematics(model, ws, q, Frames::kTcp);
    const Transform X_WT = TcpPose(model, ws);
    // The pose at the waypoint the previous step appended.
    if (waypoints != nullptr && waypoint_poses != nullptr && step > 0) waypoint_poses->push_back(X_WT);
    const Eigen::Matrix<double, 6, 1> e = WeightedError(X_WT, X_WT_target, s.rotation_scale);
    result.position_error = e.head<3>().norm();
    result.rotation_error = e.tail<3>().norm() / s.rotation_scale;
    result.steps = step;
    if (result.position_error <= s.position_tolerance &&
        result.rotation_error <= s.rotation_tolerance) {
      result.status = SteerStatus::kReached;
      return result;
    }
    if (step >= s.max_steps) {
      result.status = SteerStatus::kStepLimit;
      return result;
    }
    const double error = e.norm();
    if (step % 5 == 0) {
      if (error > (1.0 - s.min_progress) * error_5_steps_ago) {
        result.status = SteerStatus::kStalled;
        return result;
      }
      error_5_steps_ago = error;
    }

    // Jacobian of the TCP, rotation rows weighted like the error.
    TcpJacobian(model, ws, J);
    J.bottomRows<3>() *= s.rotation_scale;
    // Clamp the task-space error (selectively damped steps stay in the linear regime).
    Eigen::Matrix<double, 6, 1> de = e;
    if (error > s.max_task_step) de *= s.max_task_step / error;
    // Damped least squares; a joint at its limit that the step would push further is taken
    // out (its column zeroed) and the step solved again, so the other joints make up for it
    // instead of the arm stalling against the limit (the clamping loop of Baerlocher and
    // Boulic).
    for (int pass = 0; pass <= n; ++pass) {
      Eigen::Matrix<double, 6, 6> JJt = J * J.transpose();
      JJt.diagonal().array() += s.damping * s.damping;
      // Positive definite for any J with damping > 0: Cholesky, without LDLT's pivoting
      // (a large share of a step's cost, and not needed here).
      const Eigen::LLT<Eigen::Matrix<double, 6, 6>> solver(JJt);
      dq.noalias() = J.transpose() * solver.solve(de);
      if (s.limit_avoidance > 0) {
        // Secondary task: descend H = sum ((q - mid) / half)^4, projected by N = I - J+ J so
        // the hand's motion is unchanged.
        Step grad(n);
        for (int i = 0; i < n; ++i) {
          const double mid = 0.5 * (model.lower()[i] + model.upper()[i]);
          const double half = 0.5 * (model.upper()[i] - model.lower()[i]);
          const double x = (q[i] - mid) / half;
          grad[i] = J.col(i).squaredNorm() > 0 ? -s.limit_avoidance * 4 * x * x * x / half : 0.0;
        }
        const Eigen::Matrix<double, 6, 1> Jg = J * grad;
        dq.noalias() += grad - J.transpose() * solver.solve(Jg);
      }
      bool locked = false;
      for (int i = 0; i < n; ++i) {
        const bool at_lower = q[i] <= model.lower()[i] + 1e-9 && dq[i] < 0;
        const bool at_upper = q[i] >= model.upper()[i] - 1e-9 && dq[i] > 0;
        if ((at_lower || at_upper) && J.col(i).squaredNorm() > 0) {
          J.col(i).setZero();
          locked = true;
        }
      }
      if (!locked) break;
    }
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > s.max_joint_step) dq *= s.max_joint_step / largest;
    for (int i = 0; i < n; ++i) {
      q[i] = std::clamp(q[i] + dq[i], model.lower()[i], model.upper()[i]);
    }
    if (waypoints != nullptr) waypoints->insert(waypoints->end(), q.data(), q.data() + n);
  }
}

VecX RandomConfiguration(const RobotModel& model, Rng& rng) {
  VecX q(model.num_joints());
  for (int i = 0; i < model.num_joints(); ++i) {
    q[i] = rng.Uniform(model.lower()[i], model.upper()[i]);
  }
  return q;
}

std::optional<VecX> SolveIk(const RobotModel& model, Workspace& ws, const Transform& X_WT_target,
                            const VecX& seed, Rng& rng, const IkSettings& settings) {
  VecX q = seed;
  for (int attempt = 0; attempt <= settings.restarts; ++attempt) {
    if (attempt > 0) q = RandomConfiguration(model, rng);
    const SteerResult r = SteerToPose(model, ws, X_WT_target, settings.steering, q);
    if (r.status == SteerStatus::kReached) return q;
  }
  return std::nullopt;
}

}  // namespace jist

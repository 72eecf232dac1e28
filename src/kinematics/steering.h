// Jacobian pseudo-inverse steering (the paper's J+ steering, eq. 3) and inverse kinematics
// built on it.
#pragma once

#include <optional>
#include <vector>

#include "common/pose.h"
#include "common/rng.h"
#include "model/robot_model.h"

namespace jist {

struct SteeringSettings {
  double damping = 0.02;            ///< lambda of damped least squares, in task units (m)
  double max_joint_step = 0.04;     ///< largest change of any joint per step (rad or m)
  double max_task_step = 0.02;      ///< task error is clamped to this norm per step (Buss 2005)
  double rotation_scale = 0.15;     ///< m per rad: rotation weighted like a point 15 cm away
  double position_tolerance = 1e-3; ///< m: reached when within this and rotation_tolerance
  double rotation_tolerance = 1e-2; ///< rad
  int max_steps = 150;              ///< step limit per call
  /// Stalled when the weighted error shrinks by less than this fraction over 5 steps.
  double min_progress = 1e-3;
  /// Gain of a secondary motion in the Jacobian's null space that pulls joints away from
  /// their limits (gradient projection of sum ((q - mid) / half_range)^4); 0 disables it.
  /// A redundant arm pinned at a limit can then still turn the hand the last degrees.
  double limit_avoidance = 0.0;
};

enum class SteerStatus { kReached, kStalled, kStepLimit };

struct SteerResult {
  SteerStatus status = SteerStatus::kStepLimit;
  int steps = 0;
  double position_error = 0;  ///< m, at the end
  double rotation_error = 0;  ///< rad, at the end
};

/// Steers the arm from q toward the TCP pose X_WT_target: each step solves J dq = de by
/// damped least squares, dq = J^T (J J^T + lambda^2 I)^-1 de, with de the (clamped) pose error,
/// plus (when limit_avoidance > 0) a joint-limit avoiding motion projected into the null space
/// of J, dq clamped to max_joint_step and q clamped to the joint limits.
/// q is updated in place. When `waypoints` is non-null, each step's configuration is appended
/// to it (n values per step); when `waypoint_poses` is non-null too, the TCP pose at each of
/// them (the steering computes it anyway; it is TcpPoseAt's, to the bit). Uses ws.data
/// (leaves the kinematics of the final q in it).
SteerResult SteerToPose(const RobotModel& model, Workspace& ws, const Transform& X_WT_target,
                        const SteeringSettings& settings, VecX& q,
                        std::vector<double>* waypoints = nullptr,
                        std::vector<Transform>* waypoint_poses = nullptr);

struct IkSettings {
  SteeringSettings steering{.damping = 0.01,
                            .max_joint_step = 0.2,
                            .max_task_step = 0.1,
                            .rotation_scale = 0.15,
                            .position_tolerance = 5e-4,
                            .rotation_tolerance = 5e-3,
                            .max_steps = 300,
                            .min_progress = 1e-4};
  int restarts = 20;  ///< random restarts after the attempt from the seed
};

/// Inverse kinematics for the TCP: steering from `seed`, then from random configurations drawn
/// from rng. Returns the first configuration that reaches the pose within tolerance, or nullopt.
std::optional<VecX> SolveIk(const RobotModel& model, Workspace& ws, const Transform& X_WT_target,
                            const VecX& seed, Rng& rng, const IkSettings& settings = {});

/// A uniformly random configuration within the joint limits.
VecX RandomConfiguration(const RobotModel& model, Rng& rng);

}  // namespace jist

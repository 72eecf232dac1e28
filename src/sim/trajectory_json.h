// A time-parameterised trajectory as JSON in the shape of ROS's trajectory_msgs/JointTrajectory,
// so a controller, a ROS bridge or a plotting script reads it without knowing this project:
//
//   {"format": "jist-trajectory/1", "joint_names": ["joint_1", ...],
//    "points": [{"positions": [...], "velocities": [...], "accelerations": [...],
//                "time_from_start": {"sec": 0, "nanosec": 20000000}}, ...],
//    "duration": 2.41, "rate": 50, "velocity_scale": 0.6, "acceleration_scale": 0.5}
//
// Points are samples of the trajectory every 1/rate seconds from 0, and one at its end; units
// are the joints' (rad, rad/s, rad/s^2 for hinges). time_from_start is ROS 2's Duration.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/trajectory.h"

namespace jist {

/// Sampling rates a trajectory file may use (Hz).
inline constexpr double kMinTrajectoryRate = 1;
inline constexpr double kMaxTrajectoryRate = 1000;

/// The document described above. `joint_names` has trajectory.dof() names; `rate` in
/// [kMinTrajectoryRate, kMaxTrajectoryRate] (InputError otherwise); `timing` is recorded.
nlohmann::json TrajectoryJson(const JointTrajectory& trajectory,
                              const std::vector<std::string>& joint_names, double rate,
                              const TimingSettings& timing);

}  // namespace jist

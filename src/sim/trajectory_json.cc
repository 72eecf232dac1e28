#include "sim/trajectory_json.h"

#include <cmath>
#include <cstdint>

#include "common/check.h"

namespace jist {
namespace {

nlohmann::json Values(const VecX& v) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

nlohmann::json Duration(double seconds) {
  const int64_t ns = std::llround(seconds * 1e9);
  return {{"sec", ns / 1000000000}, {"nanosec", ns % 1000000000}};
}

}  // namespace

nlohmann::json TrajectoryJson(const JointTrajectory& trajectory,
                              const std::vector<std::string>& joint_names, double rate,
                              const TimingSettings& timing) {
  if (!(rate >= kMinTrajectoryRate && rate <= kMaxTrajectoryRate)) {
    throw InputError(StrCat("trajectory rate ", rate, " Hz: expected a number in [",
                            kMinTrajectoryRate, ", ", kMaxTrajectoryRate, "]"));
  }
  JIST_DEMAND(!trajectory.empty(), "an empty trajectory has no points");
  JIST_DEMAND(static_cast<int>(joint_names.size()) == trajectory.dof(), "the trajectory has ",
              trajectory.dof(), " joints, the names ", joint_names.size());
  const int n = trajectory.dof();
  VecX q(n), qd(n), qdd(n);
  nlohmann::json points = nlohmann::json::array();
  const double duration = trajectory.duration();
  // Samples on the rate's grid; the end is added unless the grid already lands on it.
  const auto samples = static_cast<int64_t>(std::floor(duration * rate + 1e-9));
  for (int64_t k = 0; k <= samples + 1; ++k) {
    double t = static_cast<double>(k) / rate;
    if (k > samples) {
      if (duration - static_cast<double>(samples) / rate < 1e-9) break;
      t = duration;
    }
    trajectory.Sample(t, q, qd, qdd);
    points.push_back({{"positions", Values(q)},
                      {"velocities", Values(qd)},
                      {"accelerations", Values(qdd)},
                      {"time_from_start", Duration(t)}});
  }
  return {{"format", "jist-trajectory/1"},
          {"joint_names", joint_names},
          {"points", std::move(points)},
          {"duration", duration},
          {"rate", rate},
          {"velocity_scale", timing.velocity_scale},
          {"acceleration_scale", timing.acceleration_scale}};
}

}  // namespace jist

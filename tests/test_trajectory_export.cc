// The exported trajectory (jist-trajectory/1): ROS JointTrajectory-shaped samples of the time
// parameterisation, on the rate's grid and at the end, within the limits, and the same motion
// the executor follows.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/check.h"
#include "common/rng.h"
#include "sim/trajectory.h"
#include "sim/trajectory_json.h"

namespace jist {
namespace {

std::vector<VecX> RandomPath(int n, int waypoints, uint64_t seed) {
  Rng rng(seed);
  std::vector<VecX> path;
  for (int i = 0; i < waypoints; ++i) {
    VecX q(n);
    for (int j = 0; j < n; ++j) q[j] = rng.Uniform(-1.5, 1.5);
    path.push_back(q);
  }
  return path;
}

VecX Read(const nlohmann::json& values) {
  VecX v(static_cast<Eigen::Index>(values.size()));
  for (size_t i = 0; i < values.size(); ++i) v[static_cast<Eigen::Index>(i)] = values[i];
  return v;
}

double Seconds(const nlohmann::json& duration) {
  return duration.at("sec").get<double>() + duration.at("nanosec").get<double>() * 1e-9;
}

struct Exported {
  JointTrajectory trajectory;
  nlohmann::json doc;
  VecX v, a;
  TimingSettings timing{.velocity_scale = 0.6, .acceleration_scale = 0.5};
};

Exported Export(uint64_t seed, double rate) {
  Exported e;
  e.v = VecX::Constant(3, 1.5);
  e.a = VecX::Constant(3, 8.0);
  e.trajectory = TimeParameterise(RandomPath(3, 6, seed), e.v, e.a, e.timing);
  e.doc = TrajectoryJson(e.trajectory, {"a", "b", "c"}, rate, e.timing);
  return e;
}

TEST(TrajectoryExport, PointsAreOnTheRatesGridAndOneAtTheEnd) {
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    for (double rate : {10.0, 50.0, 333.0}) {
      const Exported e = Export(seed, rate);
      const nlohmann::json& points = e.doc.at("points");
      const double duration = e.trajectory.duration();
      ASSERT_GT(duration, 0);
      EXPECT_EQ(e.doc.at("format"), "jist-trajectory/1");
      EXPECT_EQ(e.doc.at("joint_names"), (std::vector<std::string>{"a", "b", "c"}));
      EXPECT_DOUBLE_EQ(e.doc.at("duration").get<double>(), duration);
      const auto on_grid = static_cast<size_t>(std::floor(duration * rate + 1e-9)) + 1;
      EXPECT_EQ(points.size(), on_grid + 1) << "grid points and the end";
      for (size_t k = 0; k + 1 < points.size(); ++k) {
        EXPECT_NEAR(Seconds(points[k].at("time_from_start")), k / rate, 1e-9);
        EXPECT_LT(points[k].at("time_from_start").at("nanosec").get<int64_t>(), 1000000000);
      }
      EXPECT_NEAR(Seconds(points.back().at("time_from_start")), duration, 1e-9);
    }
  }
}

TEST(TrajectoryExport, StartsAndEndsAtRestOnThePathsEnds) {
  const Exported e = Export(3, 50);
  const nlohmann::json& points = e.doc.at("points");
  EXPECT_TRUE(Read(points.front().at("positions")).isApprox(e.trajectory.start(), 1e-12));
  EXPECT_TRUE(Read(points.back().at("positions")).isApprox(e.trajectory.end(), 1e-12));
  EXPECT_LT(Read(points.front().at("velocities")).norm(), 1e-9);
  EXPECT_LT(Read(points.back().at("velocities")).norm(), 1e-9);
}

TEST(TrajectoryExport, SamplesStayWithinTheScaledLimitsAndVelocityIsTheRateOfPosition) {
  const Exported e = Export(4, 200);
  const nlohmann::json& points = e.doc.at("points");
  for (size_t k = 0; k < points.size(); ++k) {
    const VecX qd = Read(points[k].at("velocities"));
    const VecX qdd = Read(points[k].at("accelerations"));
    for (int j = 0; j < 3; ++j) {
      EXPECT_LE(std::abs(qd[j]), e.timing.velocity_scale * e.v[j] + 1e-6) << k;
      EXPECT_LE(std::abs(qdd[j]), e.timing.acceleration_scale * e.a[j] + 1e-6) << k;
    }
    if (k + 2 < points.size()) {
      // Central difference of the positions against the velocity at the middle sample.
      const VecX q0 = Read(points[k].at("positions"));
      const VecX q2 = Read(points[k + 2].at("positions"));
      const VecX qd1 = Read(points[k + 1].at("velocities"));
      EXPECT_LT(((q2 - q0) * (200.0 / 2) - qd1).cwiseAbs().maxCoeff(), 0.02) << k;
    }
  }
  EXPECT_DOUBLE_EQ(e.doc.at("velocity_scale").get<double>(), 0.6);
  EXPECT_DOUBLE_EQ(e.doc.at("acceleration_scale").get<double>(), 0.5);
}

TEST(TrajectoryExport, ARateOutsideItsRangeIsAnInputError) {
  const Exported e = Export(1, 50);
  for (double rate : {0.0, 0.5, 1001.0, -3.0, std::nan("")}) {
    EXPECT_THROW(TrajectoryJson(e.trajectory, {"a", "b", "c"}, rate, e.timing), InputError)
        << rate;
  }
}

}  // namespace
}  // namespace jist

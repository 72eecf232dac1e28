// Time parameterisation of joint polylines: limits hold everywhere, the motion is smooth and
// rest-to-rest, and it stays within the stated distance of the planned polyline.
#include <cmath>

#include <gtest/gtest.h>

#include "common/check.h"
#include "common/rng.h"
#include "sim/trajectory.h"

namespace jist {
namespace {

VecX Vec(std::initializer_list<double> v) {
  VecX x(static_cast<int>(v.size()));
  int i = 0;
  for (double e : v) x[i++] = e;
  return x;
}

// A path like JIST's: many small Jacobian steps (about 0.05 rad) that curve gently.
std::vector<VecX> JistLikePath(int n, int steps, uint64_t seed, double turn = 0.3) {
  Rng rng(seed);
  std::vector<VecX> path = {VecX::Zero(n)};
  VecX direction = VecX::Zero(n);
  for (int j = 0; j < n; ++j) direction[j] = rng.Uniform(-1, 1);
  for (int i = 0; i < steps; ++i) {
    for (int j = 0; j < n; ++j) direction[j] += turn * rng.Uniform(-1, 1);
    direction.normalize();
    path.push_back(path.back() + 0.05 * direction);
  }
  return path;
}

struct Limits {
  VecX v, a;
};
Limits IiwaLimits() {
  return {Vec({1.48, 1.48, 1.75, 1.31, 2.27, 2.36, 2.36}),
          Vec({8.57, 8.57, 8.74, 11.36, 12.23, 15.72, 15.72})};
}

struct Sampled {
  double peak_velocity_ratio = 0, peak_acceleration_ratio = 0;
  double worst_distance = 0;   // from the input polyline
  double worst_fd_velocity = 0;  // finite difference of q against qd
};

Sampled SampleAll(const JointTrajectory& traj, const std::vector<VecX>& path, const Limits& l,
                  double dt = 5e-4) {
  Sampled s;
  const int n = traj.dof();
  VecX q(n), qd(n), qdd(n), q_next(n), unused(n), unused2(n);
  for (double t = 0; t <= traj.duration(); t += dt) {
    traj.Sample(t, q, qd, qdd);
    for (int j = 0; j < n; ++j) {
      s.peak_velocity_ratio = std::max(s.peak_velocity_ratio, std::abs(qd[j]) / l.v[j]);
      s.peak_acceleration_ratio = std::max(s.peak_acceleration_ratio, std::abs(qdd[j]) / l.a[j]);
    }
    s.worst_distance = std::max(s.worst_distance, DistanceToPolyline(path, q));
    // Central differences of the position against the sampled velocity.
    if (t > 1e-3 && t + 1e-5 < traj.duration()) {
      VecX q_before(n);
      traj.Position(t - 1e-5, q_before);
      traj.Position(t + 1e-5, q_next);
      const VecX fd = (q_next - q_before) / 2e-5;
      s.worst_fd_velocity = std::max(s.worst_fd_velocity, (fd - qd).cwiseAbs().maxCoeff());
    }
  }
  return s;
}

TEST(TimeParameterisation, StartsAndEndsAtRestAtThePathsEnds) {
  const auto path = JistLikePath(7, 60, 1);
  const Limits l = IiwaLimits();
  const JointTrajectory traj = TimeParameterise(path, l.v, l.a);
  ASSERT_GT(traj.duration(), 0);
  VecX q(7), qd(7), qdd(7);
  traj.Sample(0, q, qd, qdd);
  EXPECT_LT((q - path.front()).norm(), 1e-12);
  EXPECT_LT(qd.norm(), 1e-12);
  traj.Sample(traj.duration(), q, qd, qdd);
  EXPECT_LT((q - path.back()).norm(), 1e-12);
  EXPECT_LT(qd.norm(), 1e-12);
  // Just after the start and just before the end the arm moves slowly: no velocity jump.
  traj.Sample(1e-3, q, qd, qdd);
  EXPECT_LT(qd.cwiseQuotient(l.v).cwiseAbs().maxCoeff(), 0.05);
  traj.Sample(traj.duration() - 1e-3, q, qd, qdd);
  EXPECT_LT(qd.cwiseQuotient(l.v).cwiseAbs().maxCoeff(), 0.05);
}

TEST(TimeParameterisation, RespectsVelocityAndAccelerationLimitsEverywhere) {
  const Limits l = IiwaLimits();
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const auto path = JistLikePath(7, 80, seed);
    const JointTrajectory traj = TimeParameterise(path, l.v, l.a);
    const Sampled s = SampleAll(traj, path, l);
    EXPECT_LE(s.peak_velocity_ratio, 1.0 + 1e-6) << "seed " << seed;
    EXPECT_LE(s.peak_acceleration_ratio, 1.0 + 1e-6) << "seed " << seed;
    // The limits are used, not just respected: some joint reaches most of its velocity.
    EXPECT_GT(s.peak_velocity_ratio, 0.5) << "seed " << seed;
  }
}

TEST(TimeParameterisation, ScalesTheLimits) {
  const auto path = JistLikePath(7, 60, 2);
  const Limits l = IiwaLimits();
  TimingSettings half;
  half.velocity_scale = 0.5;
  half.acceleration_scale = 0.25;
  const JointTrajectory fast = TimeParameterise(path, l.v, l.a);
  const JointTrajectory slow = TimeParameterise(path, l.v, l.a, half);
  EXPECT_GT(slow.duration(), 1.5 * fast.duration());
  const Sampled s = SampleAll(slow, path, l);
  EXPECT_LE(s.peak_velocity_ratio, 0.5 + 1e-6);
  EXPECT_LE(s.peak_acceleration_ratio, 0.25 + 1e-6);
}

TEST(TimeParameterisation, VelocityIsTheDerivativeOfPosition) {
  // Continuous velocity consistent with the positions: a smooth profile, not steps.
  const auto path = JistLikePath(7, 60, 3);
  const Limits l = IiwaLimits();
  const JointTrajectory traj = TimeParameterise(path, l.v, l.a);
  const Sampled s = SampleAll(traj, path, l, 2e-3);
  EXPECT_LT(s.worst_fd_velocity, 1e-3);
}

TEST(TimeParameterisation, StaysWithinItsDeviationBoundOfThePolyline) {
  const Limits l = IiwaLimits();
  TimingSettings settings;
  settings.thinning_tolerance = 0.003;
  settings.blend_deviation = 0.006;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    // Gently curving steps, as Jacobian steering makes: thinning removes many of them.
    const auto path = JistLikePath(7, 60, seed, 0.05);
    const JointTrajectory traj = TimeParameterise(path, l.v, l.a, settings);
    EXPECT_LE(traj.deviation_bound(), 0.009 + 1e-12);
    const Sampled s = SampleAll(traj, path, l, 2e-3);
    EXPECT_LE(s.worst_distance, traj.deviation_bound() + 1e-9) << "seed " << seed;
    EXPECT_GT(traj.blends(), 0);
    EXPECT_LT(traj.thinned().size(), path.size());
  }
}

TEST(TimeParameterisation, ThinsCollinearWaypointsToTheEnds) {
  std::vector<VecX> line;
  for (int i = 0; i <= 20; ++i) line.push_back(Vec({0.05 * i, -0.02 * i}));
  const std::vector<int> kept = ThinPolyline(line, 1e-6);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept.front(), 0);
  EXPECT_EQ(kept.back(), 20);
  // A corner is kept.
  line.push_back(Vec({1.0, 0.5}));
  EXPECT_EQ(ThinPolyline(line, 1e-6).size(), 3u);
}

TEST(TimeParameterisation, StraightSegmentIsATrapezoidOrTriangle) {
  // One joint over 1 rad at v = 1, a = 2: accelerate 0.5 s, cruise 0.5 s, decelerate 0.5 s.
  const std::vector<VecX> path = {Vec({0.0}), Vec({1.0})};
  const JointTrajectory traj = TimeParameterise(path, Vec({1.0}), Vec({2.0}));
  EXPECT_NEAR(traj.duration(), 1.5, 0.01);
  VecX q(1), qd(1), qdd(1);
  traj.Sample(0.25, q, qd, qdd);
  EXPECT_NEAR(qd[0], 0.5, 0.01);
  EXPECT_NEAR(qdd[0], 2.0, 0.01);
  traj.Sample(0.75, q, qd, qdd);
  EXPECT_NEAR(qd[0], 1.0, 1e-6);
  EXPECT_NEAR(q[0], 0.5, 0.01);
  traj.Sample(1.25, q, qd, qdd);
  EXPECT_NEAR(qd[0], 0.5, 0.01);
  EXPECT_NEAR(qdd[0], -2.0, 0.01);
}

TEST(TimeParameterisation, OneWaypointIsAZeroLengthTrajectory) {
  const JointTrajectory traj = TimeParameterise({Vec({0.3, 0.4})}, Vec({1, 1}), Vec({1, 1}));
  EXPECT_EQ(traj.duration(), 0);
  VecX q(2), qd(2), qdd(2);
  traj.Sample(0.5, q, qd, qdd);
  EXPECT_DOUBLE_EQ(q[1], 0.4);
  EXPECT_EQ(qd.norm(), 0);
}

TEST(TimeParameterisation, ReversalStopsAtTheCorner) {
  const std::vector<VecX> path = {Vec({0.0}), Vec({1.0}), Vec({0.5})};
  const JointTrajectory traj = TimeParameterise(path, Vec({1.0}), Vec({2.0}));
  VecX q(1), qd(1), qdd(1);
  double highest = -1;
  for (double t = 0; t <= traj.duration(); t += 1e-3) {
    traj.Sample(t, q, qd, qdd);
    highest = std::max(highest, q[0]);
  }
  EXPECT_NEAR(highest, 1.0, 1e-3);
  traj.Sample(traj.duration(), q, qd, qdd);
  EXPECT_DOUBLE_EQ(q[0], 0.5);
}

TEST(TimeParameterisation, BadInputIsAnInputError) {
  const VecX v = Vec({1, 1}), a = Vec({1, 1});
  EXPECT_THROW(TimeParameterise({}, v, a), InputError);
  EXPECT_THROW(TimeParameterise({Vec({0, 0}), Vec({1})}, v, a), InputError);
  EXPECT_THROW(TimeParameterise({Vec({0, NAN})}, v, a), InputError);
  EXPECT_THROW(TimeParameterise({Vec({0, 0})}, Vec({1, 0}), a), InputError);
  EXPECT_THROW(TimeParameterise({Vec({0, 0})}, v, Vec({1})), InputError);
  TimingSettings bad;
  bad.velocity_scale = 1.5;
  EXPECT_THROW(TimeParameterise({Vec({0, 0})}, v, a, bad), InputError);
  try {
    TimeParameterise({Vec({0, 0})}, Vec({1, -2}), a);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_velocity[1]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace jist

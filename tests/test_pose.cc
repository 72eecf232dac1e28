// Pose arithmetic the planners lean on: interpolation along many poses of one edge gives,
// bit for bit, what interpolating each pose alone gives (Eigen's slerp), so trading one for
// the other cannot move a collision check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/pose.h"
#include "common/rng.h"
#include "common/sin_cos.h"

namespace jist {
namespace {

Quat RandomQuat(Rng& rng) {
  return Quat(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1))
      .normalized();
}

// The reference: each pose interpolated on its own, with two matrix-to-quaternion conversions
// and Eigen's slerp for every pose.
Transform EigenInterpolate(const Transform& X_a, const Transform& X_b, double s) {
  const Quat q_a(X_a.linear()), q_b(X_b.linear());
  return MakeTransform((1.0 - s) * X_a.translation() + s * X_b.translation(), q_a.slerp(s, q_b));
}

TEST(PoseInterpolation, IsEigensSlerpToTheLastBit) {
  Rng rng(31);
  int near = 0, far = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec3 p_a(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    const Vec3 p_b(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    const Quat q_a = RandomQuat(rng);
    // A third each: unrelated rotations, nearly equal ones (down to Eigen's linear-blend
    // threshold) and the same rotation (dot 1 or, negated quaternion, -1).
    Quat q_b = RandomQuat(rng);
    if (trial % 3 == 1) {
      const double angle = std::pow(10.0, rng.Uniform(-9, -2));
      q_b = q_a * Quat(Eigen::AngleAxisd(angle, RandomQuat(rng) * Vec3::UnitX()));
    } else if (trial % 3 == 2) {
      q_b = q_a;
    }
    const Transform X_a = MakeTransform(p_a, q_a), X_b = MakeTransform(p_b, q_b);
    const PoseInterpolation path(X_a, X_b);
    for (int k = 0; k <= 10; ++k) {
      const double s = k / 10.0;
      const Transform expected = EigenInterpolate(X_a, X_b, s);
      const Transform got = path.At(s);
      ASSERT_TRUE((got.matrix().array() == expected.matrix().array()).all())
          << "trial " << trial << ", s " << s << "\n" << got.matrix() << "\n" << expected.matrix();
      ASSERT_TRUE((Interpolate(X_a, X_b, s).matrix().array() == expected.matrix().array()).all());
    }
    (std::abs(Quat(X_a.linear()).dot(Quat(X_b.linear()))) >= 1 - 1e-15 ? near : far) += 1;
  }
  EXPECT_GT(near, 500);  // the linear blend is exercised
  EXPECT_GT(far, 1500);
}

// SinCos (the folded kinematics' sine and cosine) is within 4e-16 of libm on joint angles, a
// few turns either way, densely near the quadrant boundaries where the reduction switches,
// and on large arguments; NaN and infinity come out NaN as from libm.
TEST(SinCos, AgreesWithLibmTo4e16) {
  Rng rng(5);
  double worst = 0;
  auto check = [&](double x) {
    double s = 0, c = 0;
    SinCos(x, &s, &c);
    worst = std::max({worst, std::fabs(s - std::sin(x)), std::fabs(c - std::cos(x))});
  };
  for (int i = 0; i < 200000; ++i) check(rng.Uniform(-20, 20));
  for (int k = -40; k <= 40; ++k) {
    for (int j = -50; j <= 50; ++j) check(k * M_PI_4 + j * 1e-15);
  }
  for (int i = 0; i < 20000; ++i) check(rng.Uniform(-1e5, 1e5));
  for (double x : {0.0, -0.0, 1e-300, -1e-300, 1e6, -3e7, 1e300}) check(x);
  EXPECT_LT(worst, 4e-16);
  double s = 0, c = 0;
  SinCos(std::nan(""), &s, &c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  SinCos(INFINITY, &s, &c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

}  // namespace
}  // namespace jist

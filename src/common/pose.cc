#include "common/pose.h"

#include <algorithm>
#include <cmath>

namespace jist {

Transform TransformFromPosQuat(const double pos[3], const double quat_wxyz[4]) {
  return MakeTransform(Vec3(pos[0], pos[1], pos[2]),
                       Quat(quat_wxyz[0], quat_wxyz[1], quat_wxyz[2], quat_wxyz[3]).normalized());
}

Transform TransformFromPosMat(const double pos[3], const double mat9[9]) {
  Transform X = Transform::Identity();
  X.linear() << mat9[0], mat9[1], mat9[2], mat9[3], mat9[4], mat9[5], mat9[6], mat9[7], mat9[8];
  X.translation() = Vec3(pos[0], pos[1], pos[2]);
  return X;
}

Transform FrameFromZY(const Vec3& z_axis, const Vec3& y_axis, const Vec3& p) {
  const Vec3 z = z_axis.normalized();
  const Vec3 y = (y_axis - y_axis.dot(z) * z).normalized();
  Transform X = Transform::Identity();
  X.linear().col(0) = y.cross(z);
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = p;
  return X;
}

Transform MakeTransform(const Vec3& p, const Quat& q) {
  Transform X = Transform::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = p;
  return X;
}

void QuatWxyz(const Transform& X, double out[4]) {
  Quat q(X.linear());
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}

double RotationAngle(const Mat3& R_a, const Mat3& R_b) {
  const double c = 0.5 * ((R_a.transpose() * R_b).trace() - 1.0);
  return std::acos(std::clamp(c, -1.0, 1.0));
}

Mat3 RotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

Transform Interpolate(const Transform& X_a, const Transform& X_b, double s) {
  return PoseInterpolation(X_a, X_b).At(s);
}

PoseInterpolation::PoseInterpolation(const Transform& X_a, const Transform& X_b)
    : p_a_(X_a.translation()), p_b_(X_b.translation()), q_a_(X_a.linear()), q_b_(X_b.linear()) {
  // As Eigen's QuaternionBase::slerp, with what does not depend on s taken out.
  const double one = 1.0 - Eigen::NumTraits<double>::epsilon();
  const double d = q_a_.dot(q_b_);
  const double abs_d = std::abs(d);
  near_ = abs_d >= one;
  flip_ = d < 0.0;
  if (!near_) {
    theta_ = std::acos(abs_d);
    sin_theta_ = std::sin(theta_);
  }
}

Transform PoseInterpolation::At(double s) const {
  double scale0, scale1;
  if (near_) {
    scale0 = 1.0 - s;
    scale1 = s;
  } else {
    scale0 = std::sin((1.0 - s) * theta_) / sin_theta_;
    scale1 = std::sin(s * theta_) / sin_theta_;
  }
  if (flip_) scale1 = -scale1;
  const Quat q(scale0 * q_a_.coeffs() + scale1 * q_b_.coeffs());
  return MakeTransform((1.0 - s) * p_a_ + s * p_b_, q);
}

Eigen::Matrix<double, 6, 1> PoseError(const Transform& X_from, const Transform& X_to) {
  Eigen::Matrix<double, 6, 1> twist;
  twist.head<3>() = X_to.translation() - X_from.translation();
  const Eigen::AngleAxisd aa(X_to.linear() * X_from.linear().transpose());
  twist.tail<3>() = aa.angle() * aa.axis();
  return twist;
}

}  // namespace jist

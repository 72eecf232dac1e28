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
  const Quat q_a(X_a.linear());
  const Quat q_b(X_b.linear());
  return MakeTransform((1.0 - s) * X_a.translation() + s * X_b.translation(), q_a.slerp(s, q_b));
}

Eigen::Matrix<double, 6, 1> PoseError(const Transform& X_from, const Transform& X_to) {
  Eigen::Matrix<double, 6, 1> twist;
  twist.head<3>() = X_to.translation() - X_from.translation();
  const Eigen::AngleAxisd aa(X_to.linear() * X_from.linear().transpose());
  twist.tail<3>() = aa.angle() * aa.axis();
  return twist;
}

}  // namespace jist

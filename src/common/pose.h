// Rigid transforms on Eigen, with the monogram frame names used throughout the code:
// X_AB is the pose of frame B in frame A, p_AB a position, R_AB a rotation.
// MuJoCo stores quaternions as [w x y z] and rotation matrices row-major; these helpers are the
// only place where those layouts are converted.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace jist {

using Transform = Eigen::Isometry3d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

/// Transform from a position and a MuJoCo quaternion [w x y z].
Transform TransformFromPosQuat(const double pos[3], const double quat_wxyz[4]);
/// Transform from a position and a MuJoCo row-major 3x3 rotation matrix.
Transform TransformFromPosMat(const double pos[3], const double mat9[9]);
/// Transform from a position and an Eigen quaternion.
Transform MakeTransform(const Vec3& p, const Quat& q);

/// The frame at p with its z along `z` and its y along `y` made orthogonal to z (neither may be
/// zero, nor y parallel to z); x = y x z.
Transform FrameFromZY(const Vec3& z, const Vec3& y, const Vec3& p);
/// Writes the quaternion of X as [w x y z] (w >= 0).
void QuatWxyz(const Transform& X, double out[4]);

/// Rotation angle in radians of R_a^T R_b, in [0, pi].
double RotationAngle(const Mat3& R_a, const Mat3& R_b);

/// URDF-style fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
Mat3 RotationFromRpy(double roll, double pitch, double yaw);

/// Interpolates between two poses: linear in position, slerp in rotation; s in [0, 1].
Transform Interpolate(const Transform& X_a, const Transform& X_b, double s);

/// The poses along one interpolation, for many s: the rotations' quaternions and the slerp's
/// angle are found once (Interpolate finds them for every pose). At(s) is Interpolate(X_a,
/// X_b, s) to the last bit: Interpolate is At of a one-off PoseInterpolation, and the slerp
/// repeats Eigen's arithmetic.
class PoseInterpolation {
 public:
  PoseInterpolation(const Transform& X_a, const Transform& X_b);
  Transform At(double s) const;

 private:
  Vec3 p_a_, p_b_;
  Quat q_a_, q_b_;
  bool near_ = false;   // the rotations are within Eigen's threshold: linear blend
  bool flip_ = false;   // the quaternions' dot is negative: take the short way
  double theta_ = 0, sin_theta_ = 1;
};

/// 6-vector twist [v; w] that moves X_from to X_to in unit time, both expressed in the world
/// frame: v = p_to - p_from, w = log(R_to R_from^T).
Eigen::Matrix<double, 6, 1> PoseError(const Transform& X_from, const Transform& X_to);

}  // namespace jist

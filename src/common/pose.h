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
/// Writes the quaternion of X as [w x y z] (w >= 0).
void QuatWxyz(const Transform& X, double out[4]);

/// Rotation angle in radians of R_a^T R_b, in [0, pi].
double RotationAngle(const Mat3& R_a, const Mat3& R_b);

/// URDF-style fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
Mat3 RotationFromRpy(double roll, double pitch, double yaw);

/// Interpolates between two poses: linear in position, slerp in rotation; s in [0, 1].
Transform Interpolate(const Transform& X_a, const Transform& X_b, double s);

/// 6-vector twist [v; w] that moves X_from to X_to in unit time, both expressed in the world
/// frame: v = p_to - p_from, w = log(R_to R_from^T).
Eigen::Matrix<double, 6, 1> PoseError(const Transform& X_from, const Transform& X_to);

}  // namespace jist

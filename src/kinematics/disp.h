// The DISP distance of the paper (eq. 1): the largest displacement of any point of the end
// effector's convex hull between two poses. It is a metric on SE(3) (for hull points that span
// 3-D), and it bounds how far any point of the end effector travels.
#pragma once

#include "common/pose.h"

namespace jist {

/// Hull points (3 x k, in the TCP frame) moved to pose X_WT, stacked as [x0 y0 z0 x1 ...] (3k).
void StackHullPoints(const Eigen::Matrix3Xd& hull_T, const Transform& X_WT, double* out);

/// DISP between two poses given their stacked hull points (3k each).
double DispStacked(const double* a, const double* b, int k);

/// DISP between two poses of the end effector.
double Disp(const Eigen::Matrix3Xd& hull_T, const Transform& X_a, const Transform& X_b);

}  // namespace jist

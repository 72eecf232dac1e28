#include "kinematics/disp.h"

#include <cmath>

namespace jist {

void StackHullPoints(const Eigen::Matrix3Xd& hull_T, const Transform& X_WT, double* out) {
  const Mat3 R = X_WT.linear();
  const Vec3 p = X_WT.translation();
  for (int i = 0; i < hull_T.cols(); ++i) {
    const Vec3 w = R * hull_T.col(i) + p;
    out[3 * i] = w.x();
    out[3 * i + 1] = w.y();
    out[3 * i + 2] = w.z();
  }
}

double DispStacked(const double* a, const double* b, int k) {
  // The maximum of a convex function over the hull is reached at a vertex, so the hull's
  // vertices suffice. Compare squared lengths; one sqrt at the end.
  double best = 0;
  for (int i = 0; i < k; ++i) {
    const double dx = a[3 * i] - b[3 * i];
    const double dy = a[3 * i + 1] - b[3 * i + 1];
    const double dz = a[3 * i + 2] - b[3 * i + 2];
    const double d2 = dx * dx + dy * dy + dz * dz;
    if (d2 > best) best = d2;
  }
  return std::sqrt(best);
}

double Disp(const Eigen::Matrix3Xd& hull_T, const Transform& X_a, const Transform& X_b) {
  const Mat3 dR = X_a.linear() - X_b.linear();
  const Vec3 dp = X_a.translation() - X_b.translation();
  double best = 0;
  for (int i = 0; i < hull_T.cols(); ++i) {
    best = std::max(best, (dR * hull_T.col(i) + dp).squaredNorm());
  }
  return std::sqrt(best);
}

}  // namespace jist

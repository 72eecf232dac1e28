// Time parameterisation of a joint-space polyline within joint velocity and acceleration
// limits.
//
//   JointTrajectory traj = TimeParameterise(path, robot.max_velocity(), robot.max_acceleration());
//   traj.Sample(t, q, qd, qdd);   // the reference at time t, for t in [0, traj.duration()]
//
// Three stages, each with a bounded deviation from the planned polyline:
//  1. thinning: waypoints that lie within `thinning_tolerance` of the straight line through
//     their neighbours are dropped (Ramer-Douglas-Peucker in joint space), so JIST's many small
//     steering steps become a few long segments;
//  2. blending: every corner of the thinned polyline is replaced by a circular arc tangent to
//     both segments whose distance from the corner is at most `blend_deviation` (the geometric
//     path of Kunz & Stilman, RSS 2012), so the path has a continuous tangent;
//  3. timing along the path length s: the fastest profile s(t) that starts and ends at rest
//     with every joint's |qd| <= velocity_scale * v_max and |qdd| <= acceleration_scale *
//     a_max, found by a forward and a backward pass over a grid of s (on arcs half of the
//     acceleration budget is kept for the centripetal term q'' sdot^2).
// The result is rest-to-rest with a continuous velocity and a piecewise constant path
// acceleration (a trapezoid-like profile on each straight stretch), never constant velocity
// with jumps.
#pragma once

#include <vector>

#include "common/pose.h"

namespace jist {

struct TimingSettings {
  double velocity_scale = 1.0;        ///< fraction of the joint velocity limits used, (0, 1]
  double acceleration_scale = 1.0;    ///< fraction of the acceleration limits used, (0, 1]
  double thinning_tolerance = 0.002;  ///< rad: waypoints this close to the thinned line go
  double blend_deviation = 0.004;     ///< rad: largest distance of a corner's arc from it
  double grid_step = 0.002;           ///< rad of path length between grid points of the timing
};

/// A rest-to-rest trajectory along a blended polyline. Immutable; Sample() does not allocate.
class JointTrajectory {
 public:
  JointTrajectory() = default;

  int dof() const { return dof_; }
  double duration() const { return t_.empty() ? 0.0 : t_.back(); }
  double path_length() const { return s_.empty() ? 0.0 : s_.back(); }
  bool empty() const { return dof_ == 0; }

  /// The reference at time t, clamped to [0, duration()]: position, velocity, acceleration
  /// (dof() values each; the outputs must have that size).
  void Sample(double t, Eigen::Ref<VecX> q, Eigen::Ref<VecX> qd, Eigen::Ref<VecX> qdd) const;
  /// The position only.
  void Position(double t, Eigen::Ref<VecX> q) const;

  const VecX& start() const { return start_; }
  const VecX& end() const { return end_; }
  /// The waypoints kept by thinning (first and last included).
  const std::vector<VecX>& thinned() const { return thinned_; }
  /// Largest joint-space (Euclidean) distance of the blended path from the input polyline, an
  /// upper bound: thinning tolerance reached plus the largest corner deviation used (rad).
  double deviation_bound() const { return deviation_bound_; }
  /// Number of corners replaced by arcs.
  int blends() const { return blends_; }

  friend JointTrajectory TimeParameterise(const std::vector<VecX>& path, const VecX& max_velocity,
                                          const VecX& max_acceleration,
                                          const TimingSettings& settings);

 private:
  // One piece of the geometric path, starting at path length s0: a straight segment
  // p(u) = a + u * b (b a unit vector) or an arc p(u) = a + r (b cos(u/r) + c sin(u/r)).
  struct Piece {
    bool arc = false;
    double s0 = 0, length = 0, radius = 0;
    VecX a, b, c;
  };
  // Path position, tangent q'(s) and curvature vector q''(s) at path length s.
  void Geometry(double s, Eigen::Ref<VecX> q, Eigen::Ref<VecX> dq, Eigen::Ref<VecX> ddq) const;
  int PieceAt(double s) const;
  // Arc length, its rate and its acceleration at time t (inside the time grid).
  struct PathState {
    double s = 0, sd = 0, sdd = 0;
  };
  PathState PathAt(double t) const;

  int dof_ = 0;
  std::vector<Piece> pieces_;
  std::vector<double> s_, sdot_, t_;  // the timing grid: path length, speed and time
  VecX start_, end_;
  std::vector<VecX> thinned_;
  double deviation_bound_ = 0;
  int blends_ = 0;
};

/// Time-parameterises the polyline through `path` (at least one waypoint, each of the same
/// size n, finite) within the limits (n each, positive). Throws InputError naming the waypoint
/// or joint for bad input.
JointTrajectory TimeParameterise(const std::vector<VecX>& path, const VecX& max_velocity,
                                 const VecX& max_acceleration, const TimingSettings& settings = {});

/// Indices of the waypoints kept by Ramer-Douglas-Peucker thinning at `tolerance` (joint-space
/// Euclidean distance): always the first and the last.
std::vector<int> ThinPolyline(const std::vector<VecX>& path, double tolerance);

/// Joint-space (Euclidean) distance from q to the polyline through `path`.
double DistanceToPolyline(const std::vector<VecX>& path, const VecX& q);

}  // namespace jist

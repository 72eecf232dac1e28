#include "sim/trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/check.h"

namespace jist {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double PointSegmentDistance(const VecX& p, const VecX& a, const VecX& b) {
  const VecX ab = b - a;
  const double len2 = ab.squaredNorm();
  double u = len2 > 0 ? (p - a).dot(ab) / len2 : 0.0;
  u = std::clamp(u, 0.0, 1.0);
  return (a + u * ab - p).norm();
}

void CheckInput(const std::vector<VecX>& path, const VecX& vmax, const VecX& amax,
                const TimingSettings& settings) {
  if (path.empty()) throw InputError("time parameterisation: path: no waypoint");
  const int n = static_cast<int>(path.front().size());
  if (n == 0) throw InputError("time parameterisation: path: waypoints have no joint");
  for (size_t i = 0; i < path.size(); ++i) {
    if (path[i].size() != n) {
      throw InputError(StrCat("time parameterisation: path[", i, "] has ", path[i].size(),
                              " values, expected ", n));
    }
    if (!path[i].allFinite()) {
      throw InputError(StrCat("time parameterisation: path[", i, "] is not finite"));
    }
  }
  if (vmax.size() != n || amax.size() != n) {
    throw InputError(StrCat("time parameterisation: limits have ", vmax.size(), " and ",
                            amax.size(), " values, expected ", n));
  }
  for (int j = 0; j < n; ++j) {
    if (!(vmax[j] > 0) || !std::isfinite(vmax[j])) {
      throw InputError(StrCat("time parameterisation: max_velocity[", j, "] = ", vmax[j],
                              ": must be positive and finite"));
    }
    if (!(amax[j] > 0) || !std::isfinite(amax[j])) {
      throw InputError(StrCat("time parameterisation: max_acceleration[", j, "] = ", amax[j],
                              ": must be positive and finite"));
    }
  }
  auto in01 = [](double v) { return v > 0 && v <= 1; };
  if (!in01(settings.velocity_scale)) {
    throw InputError(StrCat("timing: velocity_scale ", settings.velocity_scale,
                            ": must be in (0, 1]"));
  }
  if (!in01(settings.acceleration_scale)) {
    throw InputError(StrCat("timing: acceleration_scale ", settings.acceleration_scale,
                            ": must be in (0, 1]"));
  }
  if (!(settings.thinning_tolerance >= 0) || !(settings.blend_deviation >= 0) ||
      !(settings.grid_step > 0)) {
    throw InputError(StrCat("timing: thinning_tolerance ", settings.thinning_tolerance,
                            ", blend_deviation ", settings.blend_deviation, " and grid_step ",
                            settings.grid_step, ": must be >= 0, >= 0 and > 0"));
  }
}

}  // namespace

std::vector<int> ThinPolyline(const std::vector<VecX>& path, double tolerance) {
  const int m = static_cast<int>(path.size());
  if (m <= 2) {
    std::vector<int> all(m);
    for (int i = 0; i < m; ++i) all[i] = i;
    return all;
  }
  std::vector<bool> keep(m, false);
  keep[0] = keep[m - 1] = true;
  std::vector<std::pair<int, int>> stack = {{0, m - 1}};
  while (!stack.empty()) {
    const auto [lo, hi] = stack.back();
    stack.pop_back();
    double worst = -1;
    int worst_index = -1;
    for (int i = lo + 1; i < hi; ++i) {
      const double d = PointSegmentDistance(path[i], path[lo], path[hi]);
      if (d > worst) {
        worst = d;
        worst_index = i;
      }
    }
    if (worst_index >= 0 && worst > tolerance) {
      keep[worst_index] = true;
      stack.push_back({lo, worst_index});
      stack.push_back({worst_index, hi});
    }
  }
  std::vector<int> kept;
  for (int i = 0; i < m; ++i) {
    if (keep[i]) kept.push_back(i);
  }
  return kept;
}

double DistanceToPolyline(const std::vector<VecX>& path, const VecX& q) {
  if (path.empty()) return kInf;
  if (path.size() == 1) return (path[0] - q).norm();
  double best = kInf;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    best = std::min(best, PointSegmentDistance(q, path[i], path[i + 1]));
  }
  return best;
}

JointTrajectory TimeParameterise(const std::vector<VecX>& path, const VecX& max_velocity,
                                 const VecX& max_acceleration, const TimingSettings& settings) {
  CheckInput(path, max_velocity, max_acceleration, settings);
  JointTrajectory traj;
  const int n = static_cast<int>(path.front().size());
  traj.dof_ = n;
  traj.start_ = path.front();
  traj.end_ = path.back();

  // 1. Thinning; consecutive duplicates are dropped first.
  std::vector<VecX> distinct;
  for (const VecX& q : path) {
    if (distinct.empty() || (q - distinct.back()).norm() > 1e-9) distinct.push_back(q);
  }
  for (int i : ThinPolyline(distinct, settings.thinning_tolerance)) {
    traj.thinned_.push_back(distinct[i]);
  }
  const std::vector<VecX>& w = traj.thinned_;
  const int m = static_cast<int>(w.size());
  double reached_thinning = 0;
  {
    for (const VecX& q : distinct) {
      reached_thinning = std::max(reached_thinning, DistanceToPolyline(w, q));
    }
  }

  // 2. Blending: the tangent length l_i of each interior corner's arc.
  std::vector<double> seg_len(std::max(0, m - 1));
  std::vector<VecX> seg_dir(std::max(0, m - 1));
  for (int i = 0; i + 1 < m; ++i) {
    const VecX d = w[i + 1] - w[i];
    seg_len[i] = d.norm();
    seg_dir[i] = d / seg_len[i];
  }
  std::vector<double> tangent(m, 0.0), angle(m, 0.0);
  double worst_blend = 0;
  for (int i = 1; i + 1 < m; ++i) {
    const double cos_a = std::clamp(seg_dir[i - 1].dot(seg_dir[i]), -1.0, 1.0);
    const double a = std::acos(cos_a);
    if (a < 1e-6 || settings.blend_deviation <= 0) continue;
    const double half = a / 2;
    double l = settings.blend_deviation * std::sin(half) / (1 - std::cos(half));
    l = std::min({l, seg_len[i - 1] / 2, seg_len[i] / 2});
    if (a > M_PI - 1e-3) l = 0;  // a reversal: stop at the corner instead
    tangent[i] = l;
    angle[i] = a;
    if (l > 0) worst_blend = std::max(worst_blend, l * (1 - std::cos(half)) / std::sin(half));
  }
  traj.deviation_bound_ = reached_thinning + worst_blend;

  // The pieces: segment i runs from w[i] + dir * tangent[i] to w[i+1] - dir * tangent[i+1],
  // then the arc at corner i+1.
  double s = 0;
  auto add_line = [&](const VecX& from, const VecX& dir, double length) {
    if (length <= 1e-12) return;
    JointTrajectory::Piece p;
    p.s0 = s;
    p.length = length;
    p.a = from;
    p.b = dir;
    traj.pieces_.push_back(std::move(p));
    s += length;  // (p was moved; length is the argument)
  };
  for (int i = 0; i + 1 < m; ++i) {
    add_line(w[i] + seg_dir[i] * tangent[i], seg_dir[i],
             seg_len[i] - tangent[i] - tangent[i + 1]);
    const int c = i + 1;
    if (c + 1 < m && tangent[c] > 0) {
      const double half = angle[c] / 2;
      const double r = tangent[c] / std::tan(half);
      const VecX bis = (seg_dir[c] - seg_dir[c - 1]).normalized();
      const VecX centre = w[c] + bis * (tangent[c] / std::sin(half));
      const VecX from = w[c] - seg_dir[c - 1] * tangent[c];
      JointTrajectory::Piece p;
      p.arc = true;
      p.s0 = s;
      p.radius = r;
      p.length = r * angle[c];
      p.a = centre;
      p.b = (from - centre) / r;
      p.c = seg_dir[c - 1];
      s += p.length;
      traj.pieces_.push_back(std::move(p));
      ++traj.blends_;
    }
  }

  // 3. Timing on a grid of s aligned with the pieces' ends.
  const VecX vmax = max_velocity * settings.velocity_scale;
  const VecX amax = max_acceleration * settings.acceleration_scale;
  if (traj.pieces_.empty()) {
    traj.s_ = {0.0};
    traj.sdot_ = {0.0};
    traj.t_ = {0.0};
    return traj;
  }
  std::vector<double>& gs = traj.s_;
  std::vector<int> grid_piece;  // the piece of the cell that starts at each grid point
  for (size_t k = 0; k < traj.pieces_.size(); ++k) {
    const auto& p = traj.pieces_[k];
    const int cells = std::max(1, static_cast<int>(std::ceil(p.length / settings.grid_step)));
    for (int c = 0; c < cells; ++c) {
      gs.push_back(p.s0 + p.length * c / cells);
      grid_piece.push_back(static_cast<int>(k));
    }
  }
  gs.push_back(s);
  grid_piece.push_back(static_cast<int>(traj.pieces_.size()) - 1);
  const int N = static_cast<int>(gs.size());

  // Speed limit at a point of a piece, and the path acceleration a cell allows.
  VecX q(n), dq(n), ddq(n);
  auto speed_limit = [&](int piece, double at) {
    const auto& p = traj.pieces_[piece];
    const double u = std::clamp(at - p.s0, 0.0, p.length);
    double limit = kInf;
    if (!p.arc) {
      for (int j = 0; j < n; ++j) {
        if (std::abs(p.b[j]) > 1e-12) limit = std::min(limit, vmax[j] / std::abs(p.b[j]));
      }
      return limit;
    }
    const double phi = u / p.radius;
    dq = -p.b * std::sin(phi) + p.c * std::cos(phi);
    ddq = -(p.b * std::cos(phi) + p.c * std::sin(phi)) / p.radius;
    for (int j = 0; j < n; ++j) {
      if (std::abs(dq[j]) > 1e-12) limit = std::min(limit, vmax[j] / std::abs(dq[j]));
      if (std::abs(ddq[j]) > 1e-12) limit = std::min(limit, std::sqrt(0.5 * amax[j] / std::abs(ddq[j])));
    }
    return limit;
  };
  auto accel_limit = [&](int piece, double s_lo, double s_hi) {
    const auto& p = traj.pieces_[piece];
    const double share = p.arc ? 0.5 : 1.0;
    double limit = kInf;
    for (const double at : {s_lo, 0.5 * (s_lo + s_hi), s_hi}) {
      if (!p.arc) {
        dq = p.b;
      } else {
        const double phi = std::clamp(at - p.s0, 0.0, p.length) / p.radius;
        dq = -p.b * std::sin(phi) + p.c * std::cos(phi);
      }
      for (int j = 0; j < n; ++j) {
        if (std::abs(dq[j]) > 1e-12) limit = std::min(limit, share * amax[j] / std::abs(dq[j]));
      }
    }
    return limit;
  };
  std::vector<double> vlim(N), alim(N - 1);
  for (int k = 0; k < N; ++k) {
    double v = speed_limit(grid_piece[k], gs[k]);
    if (k > 0) v = std::min(v, speed_limit(grid_piece[k - 1], gs[k]));  // the piece ending here
    vlim[k] = v;
  }
  for (int k = 0; k + 1 < N; ++k) alim[k] = accel_limit(grid_piece[k], gs[k], gs[k + 1]);
  std::vector<double> v2(N);
  v2[0] = 0;
  for (int k = 0; k + 1 < N; ++k) {
    v2[k + 1] = std::min(vlim[k + 1] * vlim[k + 1], v2[k] + 2 * alim[k] * (gs[k + 1] - gs[k]));
  }
  v2[N - 1] = 0;
  for (int k = N - 2; k >= 0; --k) {
    v2[k] = std::min(v2[k], v2[k + 1] + 2 * alim[k] * (gs[k + 1] - gs[k]));
  }
  v2[0] = 0;
  traj.sdot_.resize(N);
  traj.t_.resize(N);
  for (int k = 0; k < N; ++k) traj.sdot_[k] = std::sqrt(std::max(0.0, v2[k]));
  traj.t_[0] = 0;
  for (int k = 0; k + 1 < N; ++k) {
    const double ds = gs[k + 1] - gs[k];
    const double vsum = traj.sdot_[k] + traj.sdot_[k + 1];
    JIST_DEMAND(vsum > 0, "a timing cell at rest at both ends");
    traj.t_[k + 1] = traj.t_[k] + 2 * ds / vsum;
  }
  return traj;
}

int JointTrajectory::PieceAt(double s) const {
  // The last piece whose s0 <= s.
  int lo = 0, hi = static_cast<int>(pieces_.size()) - 1;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (pieces_[mid].s0 <= s) {
      lo = mid;
    } else {
      hi = mid - 1;
    }
  }
  return lo;
}

void JointTrajectory::Geometry(double s, Eigen::Ref<VecX> q, Eigen::Ref<VecX> dq,
                               Eigen::Ref<VecX> ddq) const {
  const Piece& p = pieces_[PieceAt(s)];
  const double u = std::clamp(s - p.s0, 0.0, p.length);
  if (!p.arc) {
    q = p.a + u * p.b;
    dq = p.b;
    ddq.setZero();
    return;
  }
  const double phi = u / p.radius;
  const double c = std::cos(phi), sn = std::sin(phi);
  q = p.a + p.radius * (p.b * c + p.c * sn);
  dq = -p.b * sn + p.c * c;
  ddq = -(p.b * c + p.c * sn) / p.radius;
}

JointTrajectory::PathState JointTrajectory::PathAt(double t) const {
  t = std::max(t, 0.0);
  const int k = static_cast<int>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  const int cell = std::clamp(k, 0, static_cast<int>(t_.size()) - 2);
  const double ds = s_[cell + 1] - s_[cell];
  // Constant path acceleration within a cell: sdot^2 is linear in s.
  const double a = (sdot_[cell + 1] * sdot_[cell + 1] - sdot_[cell] * sdot_[cell]) / (2 * ds);
  const double tau = t - t_[cell];
  PathState p;
  p.s = std::min(s_[cell] + sdot_[cell] * tau + 0.5 * a * tau * tau, s_[cell + 1]);
  p.sd = std::max(0.0, sdot_[cell] + a * tau);
  p.sdd = a;
  return p;
}

void JointTrajectory::Sample(double t, Eigen::Ref<VecX> q, Eigen::Ref<VecX> qd,
                             Eigen::Ref<VecX> qdd) const {
  JIST_DEMAND(q.size() == dof_ && qd.size() == dof_ && qdd.size() == dof_,
              "Sample: outputs must have ", dof_, " values");
  if (pieces_.empty()) {
    q = end_;
    qd.setZero();
    qdd.setZero();
    return;
  }
  if (t >= duration()) {
    q = end_;
    qd.setZero();
    qdd.setZero();
    return;
  }
  const PathState p = PathAt(t);
  // q and qdd hold q(s) and q''(s) here; qd holds q'(s).
  Geometry(p.s, q, qd, qdd);
  qdd = qd * p.sdd + qdd * (p.sd * p.sd);
  qd *= p.sd;
}

void JointTrajectory::Position(double t, Eigen::Ref<VecX> q) const {
  if (pieces_.empty() || t >= duration()) {
    q = end_;
    return;
  }
  const double s = PathAt(t).s;
  const Piece& p = pieces_[PieceAt(s)];
  const double u = std::clamp(s - p.s0, 0.0, p.length);
  if (!p.arc) {
    q = p.a + u * p.b;
  } else {
    const double phi = u / p.radius;
    q = p.a + p.radius * (p.b * std::cos(phi) + p.c * std::sin(phi));
  }
}

}  // namespace jist

#include "manipulation/mesh_grasps.h"

#include <algorithm>
#include <cmath>

namespace jist {
namespace {

using Vec2 = Eigen::Vector2d;

const double kFrictionCos = std::cos(15 * M_PI / 180);  // pads: 15 degrees off square
constexpr double kSupportClearance = 0.005;  // contacts this far above the support at least
constexpr double kSealTolerance = 0.002;     // the face under the lip: within 2 mm of flat
constexpr int kMaxPairs = 48;                 // antipodal pairs kept, spread over the object
constexpr int kMaxSuctionPoints = 40;
constexpr double kPowerTopTolerance = 0.01;  // m: ReFlex power grasps from above
constexpr double kPadPatch = 0.005;           // m: a pad's support around its contact
constexpr double kPadPatchTolerance = 0.001;  // m

struct SurfacePoint {
  Vec3 p;
  Vec3 n;  // outward
};

// Points on every face: its centre and a grid of `spacing`.
std::vector<SurfacePoint> SurfacePoints(const ConvexHull& hull, double spacing) {
  std::vector<SurfacePoint> out;
  for (const HullFacet& f : hull.facets) {
    if (f.polygon.size() < 3 || f.area < 1e-8) continue;
    const Vec3 u = (f.polygon[1] - f.polygon[0]).normalized();
    const Vec3 v = f.normal.cross(u);
    std::vector<Vec2> poly;
    Vec2 lo = Vec2::Constant(1e9), hi = Vec2::Constant(-1e9);
    for (const Vec3& c : f.polygon) {
      poly.emplace_back(c.dot(u), c.dot(v));
      lo = lo.cwiseMin(poly.back());
      hi = hi.cwiseMax(poly.back());
    }
    auto inside = [&](const Vec2& q) {
      for (size_t i = 0; i < poly.size(); ++i) {
        const Vec2 e = poly[(i + 1) % poly.size()] - poly[i], r = q - poly[i];
        if (e.x() * r.y() - e.y() * r.x() < 0) return false;
      }
      return true;
    };
    // The face's centre first (where a cup or a pad goes most naturally), then the grid.
    Vec3 centre = Vec3::Zero();
    for (const Vec3& corner : f.polygon) centre += corner;
    out.push_back({centre / static_cast<double>(f.polygon.size()), f.normal});
    const Vec2 span = hi - lo;
    const int nu = std::max(1, static_cast<int>(span.x() / spacing));
    const int nv = std::max(1, static_cast<int>(span.y() / spacing));
    if (nu == 1 && nv == 1) continue;
    for (int i = 0; i < nu; ++i) {
      for (int j = 0; j < nv; ++j) {
        const Vec2 q = lo + Vec2((i + 0.5) * span.x() / nu, (j + 0.5) * span.y() / nv);
        if (inside(q)) out.push_back({q.x() * u + q.y() * v + f.offset * f.normal, f.normal});
      }
    }
  }
  return out;
}

double GridSpacing(const ConvexHull& hull) {
  double area = 0;
  for (const HullFacet& f : hull.facets) area += f.area;
  return std::max(0.006, std::sqrt(area / 600));
}

struct Pair {
  Vec3 centre;  // between the contacts
  Vec3 axis;    // closing direction, unit
  double width;
  double alignment;  // cosine between the exit face's normal and the axis
};

// Antipodal pairs, spread over the object: side-closing (horizontal axis) first.
std::vector<Pair> AntipodalPairs(const MeshShape& mesh) {
  const ConvexHull& hull = mesh.hull;
  const double bottom = -mesh.half_size.z();
  std::vector<Pair> pairs;
  for (const SurfacePoint& s : SurfacePoints(hull, GridSpacing(hull))) {
    const Vec3 u = -s.n;
    const Vec3 origin = s.p + 1e-7 * u;
    double t;
    Vec3 m;
    if (!hull.RayExit(origin, u, &t, &m) || m.dot(u) < kFrictionCos || t < 1e-3) continue;
    const Vec3 q = origin + t * u;
    if (std::min(s.p.z(), q.z()) < bottom + kSupportClearance) continue;
    pairs.push_back({(s.p + q) / 2, u, t, m.dot(u)});
  }
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    const double ha = std::abs(a.axis.z()), hb = std::abs(b.axis.z());
    if (std::abs(ha - hb) > 1e-6) return ha < hb;
    return a.alignment > b.alignment;
  });
  // Keep pairs apart from each other in place or in direction, widening the spacing until
  // at most kMaxPairs remain, so the kept ones cover the whole object.
  const double same_axis = std::cos(12 * M_PI / 180);
  for (double apart = std::max(0.012, 2 * GridSpacing(hull));; apart *= 1.25) {
    std::vector<Pair> kept;
    for (const Pair& p : pairs) {
      bool distinct = true;
      for (const Pair& k : kept) {
        if ((p.centre - k.centre).norm() < apart && std::abs(p.axis.dot(k.axis)) > same_axis) {
          distinct = false;
          break;
        }
      }
      if (distinct) kept.push_back(p);
    }
    if (static_cast<int>(kept.size()) <= kMaxPairs) return kept;
  }
}

// Approach directions square to the axis, every 45 degrees, none from below; the first is
// horizontal when the axis is not vertical.
std::vector<Vec3> Approaches(const Vec3& axis) {
  Vec3 e1 = axis.cross(Vec3::UnitZ());
  if (e1.norm() < 0.1) e1 = axis.cross(Vec3::UnitX());
  e1.normalize();
  const Vec3 e2 = axis.cross(e1);
  std::vector<Vec3> out;
  for (int k = 0; k < 8; ++k) {
    const Vec3 a = std::cos(k * M_PI / 4) * e1 + std::sin(k * M_PI / 4) * e2;
    if (a.z() <= 0.25) out.push_back(a);
  }
  return out;
}

// The pads rest on the object around both contacts: 5 mm across and along the approach, the
// surface stays within 1 mm of where a pad would be (a contact at a face's edge would pivot).
bool PadsSupported(const ConvexHull& hull, const Pair& p, const Vec3& approach) {
  const Vec3 across = approach.cross(p.axis).normalized();
  for (const double side : {-0.5, 0.5}) {
    const Vec3 contact = p.centre + side * p.width * p.axis;
    for (const Vec3& d : {across, approach}) {
      for (const double sign : {-1.0, 1.0}) {
        if (hull.PlaneDistance(contact + sign * kPadPatch * d) > kPadPatchTolerance) return false;
      }
    }
  }
  return true;
}

// The line through `point` along `direction` passes through the hull.
bool LineMeets(const ConvexHull& hull, const Vec3& point, const Vec3& direction) {
  double t;
  Vec3 normal;
  return hull.RayEnter(point + direction, -direction, &t, &normal);
}

// Side approaches first, then from above, then tilted.
int ApproachRank(const Grasp& g) {
  const double z = g.X_OG.linear()(2, 2);
  if (std::abs(z) < 0.3) return 0;
  if (z < -0.9) return 1;
  return 2;
}

std::vector<Grasp> Parallel(const MeshShape& mesh, const GraspGeometry& g) {
  std::vector<Grasp> grasps;
  for (const Pair& p : AntipodalPairs(mesh)) {
    if (p.width + 2 * g.finger_clearance > g.parallel_open_gap ||
        p.width < g.parallel_closed_gap + 0.003) {
      continue;
    }
    for (const Vec3& a : Approaches(p.axis)) {
      if (!PadsSupported(mesh.hull, p, a)) continue;
      grasps.push_back({GraspFrame(a, p.axis, p.centre), 0.0, "antipodal", p.width});
    }
  }
  return grasps;
}

std::vector<Grasp> Reflex(const MeshShape& mesh, const GraspGeometry& g) {
  std::vector<Grasp> grasps;
  const double c = mesh.half_size.z();
  const double power_top = std::max(c - (g.reflex_palm_behind_tcp - 0.01),
                                    -c + g.reflex_tips_beyond_tcp + 0.01);
  for (const Pair& p : AntipodalPairs(mesh)) {
    // Power: fingers and thumb close along the TCP's x; the hand is not symmetric, so both
    // senses of the axis.
    if (p.width + 2 * g.finger_clearance <= g.reflex_power_max_width) {
      for (const Vec3& a : Approaches(p.axis)) {
        if (!PadsSupported(mesh.hull, p, a)) continue;
        // As for boxes and cylinders: from the side no higher than a third of the half height
        // above the middle, with fingers 1 and 2 (either side of the thumb along the TCP's y)
        // on the object too; from above where the palm stops a centimetre over the top, the
        // fingers curling in below the TCP; never tilted.
        if (std::abs(a.z()) < 0.3) {
          const Vec3 y = a.cross(p.axis).normalized();
          if (p.centre.z() > c / 3 + kPowerTopTolerance ||
              !LineMeets(mesh.hull, p.centre + g.reflex_finger_spread * y, p.axis) ||
              !LineMeets(mesh.hull, p.centre - g.reflex_finger_spread * y, p.axis)) {
            continue;
          }
        } else if (a.z() > -0.9 || std::abs(p.centre.z() - power_top) > kPowerTopTolerance) {
          continue;
        }
        for (const double sense : {1.0, -1.0}) {
          const Vec3 x = sense * p.axis;
          grasps.push_back({GraspFrame(a, a.cross(x), p.centre), 0.0, "power", p.width});
        }
      }
    }
    // Pinch from above: fingers 1 and 2 meet at the pinch point, across a horizontal axis
    // near the top.
    if (p.width + 2 * g.finger_clearance <= g.reflex_pinch_max_width &&
        std::abs(p.axis.z()) < 0.1 && p.centre.z() > mesh.half_size.z() - 0.04) {
      Transform X = GraspFrame(-Vec3::UnitZ(), p.axis, Vec3::Zero());
      X.translation() = p.centre - X.linear() * g.reflex_pinch_point;
      grasps.push_back({X, M_PI / 2, "pinch", p.width});
    }
  }
  return grasps;
}

// The cup seals where the face under its whole lip lies within the tolerance of its plane.
bool Seals(const ConvexHull& hull, const SurfacePoint& s, double radius) {
  Vec3 u = s.n.cross(Vec3::UnitZ());
  if (u.norm() < 0.1) u = s.n.cross(Vec3::UnitX());
  u.normalize();
  const Vec3 v = s.n.cross(u);
  constexpr double kAbove = 0.01;
  for (int k = 0; k < 12; ++k) {
    const Vec3 rim = s.p + radius * (std::cos(k * M_PI / 6) * u + std::sin(k * M_PI / 6) * v);
    double t;
    Vec3 normal;
    if (!hull.RayEnter(rim + kAbove * s.n, -s.n, &t, &normal)) return false;
    if (std::abs(t - kAbove) > kSealTolerance) return false;
  }
  return true;
}

std::vector<Grasp> Vacuum(const MeshShape& mesh, const GraspGeometry& g) {
  std::vector<SurfacePoint> points;
  for (const SurfacePoint& s : SurfacePoints(mesh.hull, std::max(0.01, GridSpacing(mesh.hull)))) {
    if (s.n.z() < -0.3) continue;  // faces down, toward the support
    if (!Seals(mesh.hull, s, g.vacuum_cup_diameter / 2)) continue;
    points.push_back(s);
  }
  // Faces up first, then spread: a kept point is a cup's width from the others.
  std::stable_sort(points.begin(), points.end(),
                   [](const SurfacePoint& a, const SurfacePoint& b) {
                     return a.n.z() > b.n.z() + 1e-6;
                   });
  std::vector<SurfacePoint> kept;
  for (const SurfacePoint& s : points) {
    bool distinct = true;
    for (const SurfacePoint& k : kept) {
      distinct = distinct && ((s.p - k.p).norm() >= g.vacuum_cup_diameter || s.n.dot(k.n) < 0.9);
    }
    if (distinct) kept.push_back(s);
    if (static_cast<int>(kept.size()) == kMaxSuctionPoints) break;
  }
  std::vector<Grasp> grasps;
  for (const SurfacePoint& s : kept) {
    Vec3 roll = s.n.cross(Vec3::UnitZ());
    if (roll.norm() < 0.1) roll = Vec3::UnitX();
    roll.normalize();
    for (const Vec3& y : {roll, Vec3(s.n.cross(roll))}) {
      grasps.push_back({GraspFrame(-s.n, y, s.p + s.n * g.vacuum_standoff), 0.0, "suction", 0.0});
    }
  }
  return grasps;
}

}  // namespace

std::vector<Grasp> MeshGrasps(GripperKind kind, const MeshShape& mesh, const GraspGeometry& g) {
  std::vector<Grasp> grasps;
  switch (kind) {
    case GripperKind::kParallel: grasps = Parallel(mesh, g); break;
    case GripperKind::kReflex: grasps = Reflex(mesh, g); break;
    case GripperKind::kVacuum: grasps = Vacuum(mesh, g); break;
  }
  std::stable_sort(grasps.begin(), grasps.end(), [](const Grasp& a, const Grasp& b) {
    return ApproachRank(a) < ApproachRank(b);
  });
  return grasps;
}

}  // namespace jist

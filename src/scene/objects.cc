#include "scene/objects.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/check.h"

namespace jist {
namespace {

using Vec2 = Eigen::Vector2d;

// A footprint as a convex polygon (boxes) or a circle (cylinders).
struct Footprint {
  bool circle = false;
  Vec2 centre = Vec2::Zero();
  double radius = 0;
  std::array<Vec2, 4> corners{};  // counter-clockwise, for boxes
};

Footprint FootprintOf(const SceneObject& o) {
  Footprint f;
  f.centre = o.X_WO.translation().head<2>();
  if (o.shape.kind == ShapeKind::kCylinder) {
    f.circle = true;
    f.radius = o.shape.half_size.x();
    return f;
  }
  const Vec2 ex = o.X_WO.linear().block<2, 1>(0, 0).normalized() * o.shape.half_size.x();
  const Vec2 ey = o.X_WO.linear().block<2, 1>(0, 1).normalized() * o.shape.half_size.y();
  f.corners = {f.centre + ex + ey, f.centre - ex + ey, f.centre - ex - ey, f.centre + ex - ey};
  return f;
}

double PointSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

bool InsidePolygon(const Vec2& p, const std::array<Vec2, 4>& c) {
  for (int i = 0; i < 4; ++i) {
    const Vec2 e = c[(i + 1) % 4] - c[i];
    const Vec2 r = p - c[i];
    if (e.x() * r.y() - e.y() * r.x() < 0) return false;
  }
  return true;
}

double PointPolygon(const Vec2& p, const std::array<Vec2, 4>& c) {
  if (InsidePolygon(p, c)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) best = std::min(best, PointSegment(p, c[i], c[(i + 1) % 4]));
  return best;
}

bool SegmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  auto cross = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

double PolygonPolygon(const std::array<Vec2, 4>& p, const std::array<Vec2, 4>& q) {
  for (int i = 0; i < 4; ++i) {
    if (InsidePolygon(p[i], q) || InsidePolygon(q[i], p)) return -1.0;
    for (int j = 0; j < 4; ++j) {
      if (SegmentsCross(p[i], p[(i + 1) % 4], q[j], q[(j + 1) % 4])) return -1.0;
    }
  }
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      best = std::min(best, PointSegment(p[i], q[j], q[(j + 1) % 4]));
      best = std::min(best, PointSegment(q[i], p[j], p[(j + 1) % 4]));
    }
  }
  return best;
}

}  // namespace

const char* ShapeKindName(ShapeKind kind) { return kind == ShapeKind::kBox ? "box" : "cylinder"; }

ShapeKind ParseShapeKind(const std::string& name, const std::string& field) {
  if (name == "box") return ShapeKind::kBox;
  if (name == "cylinder") return ShapeKind::kCylinder;
  throw InputError(StrCat(field, ": unknown object type '", name, "'; valid types: box, cylinder"));
}

double FootprintGap(const SceneObject& a, const SceneObject& b) {
  const Footprint fa = FootprintOf(a), fb = FootprintOf(b);
  if (fa.circle && fb.circle) return (fa.centre - fb.centre).norm() - fa.radius - fb.radius;
  if (fa.circle) return PointPolygon(fa.centre, fb.corners) > 0
                            ? PointPolygon(fa.centre, fb.corners) - fa.radius
                            : -1.0;
  if (fb.circle) return PointPolygon(fb.centre, fa.corners) > 0
                            ? PointPolygon(fb.centre, fa.corners) - fb.radius
                            : -1.0;
  return PolygonPolygon(fa.corners, fb.corners);
}

double FootprintDistance(const SceneObject& o, const Eigen::Vector2d& p) {
  const Footprint f = FootprintOf(o);
  if (f.circle) return std::max(0.0, (p - f.centre).norm() - f.radius);
  return PointPolygon(p, f.corners);
}

std::string ObjectsMjcf(const std::vector<SceneObject>& objects) {
  std::ostringstream out;
  out.precision(10);
  out << "<mujoco model=\"objects\">\n  <compiler angle=\"radian\" eulerseq=\"XYZ\" "
         "autolimits=\"true\"/>\n  <default>\n    <default class=\"object\">\n"
         "      <geom group=\"2\" contype=\"1\" conaffinity=\"1\" condim=\"4\" "
         "friction=\"1 0.01 0.0005\" solref=\"0.005 1\"/>\n    </default>\n  </default>\n"
         "  <worldbody>\n";
  for (const SceneObject& o : objects) {
    const Vec3 p = o.X_WO.translation();
    const Quat q(o.X_WO.linear());
    out << "    <body name=\"" << o.name << "\" pos=\"" << p.x() << " " << p.y() << " " << p.z()
        << "\" quat=\"" << q.w() << " " << q.x() << " " << q.y() << " " << q.z()
        << "\" childclass=\"object\">\n"
        << "      <freejoint name=\"" << o.name << "_free\"/>\n"
        << "      <geom name=\"" << o.name << "_geom\" type=\"" << ShapeKindName(o.shape.kind)
        << "\" size=\"";
    if (o.shape.kind == ShapeKind::kBox) {
      out << o.shape.half_size.x() << " " << o.shape.half_size.y() << " " << o.shape.half_size.z();
    } else {
      out << o.shape.half_size.x() << " " << o.shape.half_size.z();
    }
    out << "\" mass=\"" << o.mass << "\" rgba=\"" << o.rgb.x() << " " << o.rgb.y() << " "
        << o.rgb.z() << " 1\"/>\n    </body>\n";
  }
  out << "  </worldbody>\n</mujoco>\n";
  return out.str();
}

}  // namespace jist

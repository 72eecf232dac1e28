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

std::string XmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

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
  if (o.shape.kind == ShapeKind::kMesh && std::abs(o.X_WO.linear()(2, 2)) < 1 - 1e-9) {
    // A mesh set down on another face: the rectangle, square to its most horizontal axis,
    // around its hull's vertices seen from above.
    const Mat3 R = o.X_WO.linear();
    const int axis = std::hypot(R(0, 0), R(1, 0)) >= std::hypot(R(0, 1), R(1, 1)) ? 0 : 1;
    const Vec2 u = R.block<2, 1>(0, axis).normalized();
    const Vec2 v(-u.y(), u.x());
    double u0 = std::numeric_limits<double>::infinity(), u1 = -u0, v0 = u0, v1 = -u0;
    for (const Vec3& p : o.shape.mesh->hull.vertices) {
      const Vec2 q = (R * p).head<2>();
      u0 = std::min(u0, q.dot(u)), u1 = std::max(u1, q.dot(u));
      v0 = std::min(v0, q.dot(v)), v1 = std::max(v1, q.dot(v));
    }
    f.corners = {f.centre + u1 * u + v1 * v, f.centre + u0 * u + v1 * v,
                 f.centre + u0 * u + v0 * v, f.centre + u1 * u + v0 * v};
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

const char* ShapeKindName(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::kBox: return "box";
    case ShapeKind::kCylinder: return "cylinder";
    case ShapeKind::kMesh: return "mesh";
  }
  return "?";
}

ShapeKind ParseShapeKind(const std::string& name, const std::string& field) {
  if (name == "box") return ShapeKind::kBox;
  if (name == "cylinder") return ShapeKind::kCylinder;
  if (name == "mesh") return ShapeKind::kMesh;
  throw InputError(StrCat(field, ": unknown object type '", name,
                          "'; valid types: box, cylinder, mesh"));
}

std::string ObjectShape::Describe() const {
  std::ostringstream out;
  out.precision(3);
  switch (kind) {
    case ShapeKind::kBox:
      out << "box " << 2 * half_size.x() << " x " << 2 * half_size.y() << " x "
          << 2 * half_size.z() << " m";
      break;
    case ShapeKind::kCylinder:
      out << "cylinder " << 2 * half_size.x() << " m across, " << 2 * half_size.z() << " m high";
      break;
    case ShapeKind::kMesh:
      out << "mesh " << (mesh ? mesh->file.filename().string() : "?") << " (" << 2 * half_size.x()
          << " x " << 2 * half_size.y() << " x " << 2 * half_size.z() << " m)";
      break;
  }
  return out.str();
}

ObjectShape MeshObjectShape(std::shared_ptr<const MeshShape> mesh) {
  ObjectShape shape;
  shape.kind = ShapeKind::kMesh;
  shape.half_size = mesh->half_size;
  shape.mesh = std::move(mesh);
  return shape;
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

double ShapeSupport(const ObjectShape& shape, const Vec3& d) {
  const Vec3& h = shape.half_size;
  switch (shape.kind) {
    case ShapeKind::kBox: return h.cwiseProduct(d.cwiseAbs()).sum();
    case ShapeKind::kCylinder: return h.z() * std::abs(d.z()) + h.x() * d.head<2>().norm();
    case ShapeKind::kMesh: {
      double best = -std::numeric_limits<double>::infinity();
      for (const Vec3& v : shape.mesh->hull.vertices) best = std::max(best, d.dot(v));
      return best;
    }
  }
  return 0;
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
         "  <asset>\n";
  // A mesh geom's pose in its body is the file frame's pose in the object frame.
  for (const SceneObject& o : objects) {
    if (o.shape.kind != ShapeKind::kMesh) continue;
    const double s = o.shape.mesh->scale;
    out << "    <mesh name=\"" << o.name << "_mesh\" file=\"" << XmlEscape(o.shape.mesh->file.string())
        << "\" scale=\"" << s << " " << s << " " << s << "\" inertia=\"convex\"/>\n";
  }
  out << "  </asset>\n  <worldbody>\n";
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
    } else if (o.shape.kind == ShapeKind::kCylinder) {
      out << o.shape.half_size.x() << " " << o.shape.half_size.z();
    } else {
      const Transform& X = o.shape.mesh->X_OF;
      const Quat qm(X.linear());
      out << "0 0 0\" mesh=\"" << o.name << "_mesh\" pos=\"" << X.translation().x() << " "
          << X.translation().y() << " " << X.translation().z() << "\" quat=\"" << qm.w() << " "
          << qm.x() << " " << qm.y() << " " << qm.z();
    }
    out << "\" mass=\"" << o.mass << "\" rgba=\"" << o.rgb.x() << " " << o.rgb.y() << " "
        << o.rgb.z() << " 1\"/>\n    </body>\n";
  }
  out << "  </worldbody>\n</mujoco>\n";
  return out.str();
}

}  // namespace jist

#include "scene/clutter.h"

#include <cmath>

#include "common/check.h"

namespace jist {
namespace {

struct Prototype {
  const char* label;
  ShapeKind kind;
  double x, y, z;  // full extents (cylinders: diameter, diameter, height)
  double mass;
};

// Everyday objects of a kitchen or warehouse shelf (sizes of common packaging).
constexpr Prototype kClutter[] = {
    {"soda can", ShapeKind::kCylinder, 0.066, 0.066, 0.122, 0.35},
    {"soup can", ShapeKind::kCylinder, 0.068, 0.068, 0.100, 0.35},
    {"bottle", ShapeKind::kCylinder, 0.070, 0.070, 0.210, 0.50},
    {"jar", ShapeKind::kCylinder, 0.080, 0.080, 0.110, 0.40},
    {"tea box", ShapeKind::kBox, 0.070, 0.050, 0.130, 0.15},
    {"cracker box", ShapeKind::kBox, 0.160, 0.060, 0.210, 0.40},
    {"sugar box", ShapeKind::kBox, 0.090, 0.040, 0.170, 0.45},
    {"block", ShapeKind::kBox, 0.060, 0.060, 0.060, 0.20},
    {"spray can", ShapeKind::kCylinder, 0.050, 0.050, 0.190, 0.30},
    {"spice jar", ShapeKind::kCylinder, 0.045, 0.045, 0.090, 0.12},
    {"juice box", ShapeKind::kBox, 0.060, 0.040, 0.100, 0.25},
};

const Vec3 kClutterColours[] = {{0.25, 0.4, 0.7}, {0.55, 0.55, 0.6}, {0.6, 0.45, 0.3},
                                {0.45, 0.3, 0.55}, {0.3, 0.55, 0.6}, {0.7, 0.7, 0.65},
                                {0.35, 0.35, 0.4}, {0.65, 0.35, 0.35}};

// The target fits every end effector: 35-55 mm across for the parallel jaws (25-67 mm), a top
// face wider than the 34 mm suction cup, short enough for a shelf bin.
SceneObject DrawTarget(const SceneSpec& spec, Rng& rng) {
  SceneObject t;
  t.name = "target";
  t.rgb = Vec3(0.2, 0.8, 0.25);
  if (!spec.target_shapes.empty()) {
    const ObjectPrototype& proto = spec.target_shapes[rng.UniformIndex(spec.target_shapes.size())];
    t.label = proto.label;
    t.shape = proto.shape;
    t.mass = proto.mass;
    return t;
  }
  if (rng.Bernoulli(0.5)) {
    t.label = "box";
    t.shape.kind = ShapeKind::kBox;
    // One draw per statement, here and below: the order of a call's arguments differs between
    // compilers, and a seed must draw the same scene under every one. The orders kept are
    // those the seeds' scenes (and the benchmark records) were drawn in.
    const double z = rng.Uniform(0.10, 0.15);
    const double y = rng.Uniform(0.045, 0.065);
    const double x = rng.Uniform(0.04, 0.055);
    t.shape.half_size = Vec3(x, y, z) / 2;
  } else {
    t.label = "cylinder";
    t.shape.kind = ShapeKind::kCylinder;
    const double r = rng.Uniform(0.021, 0.0275);
    t.shape.half_size = Vec3(r, r, rng.Uniform(0.10, 0.15) / 2);
  }
  t.mass = rng.Uniform(0.15, 0.3);
  return t;
}

Transform Upright(const Eigen::Vector2d& xy, double z, double yaw) {
  return MakeTransform(Vec3(xy.x(), xy.y(), z), Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())));
}

// The footprint of `o` lies inside the region, `margin` away from its edges.
bool FootprintInside(const SceneObject& o, const SurfaceRegion& region, double margin) {
  const Eigen::Vector2d c = o.X_WO.translation().head<2>();
  const Eigen::Vector2d lo = region.centre - region.half_size + Eigen::Vector2d::Constant(margin);
  const Eigen::Vector2d hi = region.centre + region.half_size - Eigen::Vector2d::Constant(margin);
  auto inside = [&](const Eigen::Vector2d& p) {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  };
  if (o.shape.kind == ShapeKind::kCylinder) {
    const double r = o.shape.half_size.x();
    return inside(c + Eigen::Vector2d(r, r)) && inside(c - Eigen::Vector2d(r, r));
  }
  const Eigen::Vector2d ex = o.X_WO.linear().block<2, 1>(0, 0).normalized() * o.shape.half_size.x();
  const Eigen::Vector2d ey = o.X_WO.linear().block<2, 1>(0, 1).normalized() * o.shape.half_size.y();
  return inside(c + ex + ey) && inside(c + ex - ey) && inside(c - ex + ey) && inside(c - ex - ey);
}

// Distance from a point to the half-strip (0 inside).
double PointCorridor(const Eigen::Vector2d& p, const Eigen::Vector2d& origin,
                     const Eigen::Vector2d& direction, double half_width) {
  const Eigen::Vector2d side(-direction.y(), direction.x());
  const double u = (p - origin).dot(direction);
  const double v = std::max(0.0, std::abs((p - origin).dot(side)) - half_width);
  return u >= 0 ? v : std::hypot(u, v);
}

}  // namespace

double CorridorGap(const SceneObject& o, const Eigen::Vector2d& origin,
                   const Eigen::Vector2d& direction, double half_width) {
  const Eigen::Vector2d c = o.X_WO.translation().head<2>();
  if (o.shape.kind == ShapeKind::kCylinder) {
    return std::max(0.0, PointCorridor(c, origin, direction, half_width) - o.shape.half_size.x());
  }
  // The strip is convex, so the box's nearest point lies on its outline or inside: sample the
  // outline every 2 mm (and the centre, for a box that covers the strip's edge).
  const Eigen::Vector2d ex = o.X_WO.linear().block<2, 1>(0, 0).normalized() * o.shape.half_size.x();
  const Eigen::Vector2d ey = o.X_WO.linear().block<2, 1>(0, 1).normalized() * o.shape.half_size.y();
  const Eigen::Vector2d corners[4] = {c + ex + ey, c - ex + ey, c - ex - ey, c + ex - ey};
  double best = PointCorridor(c, origin, direction, half_width);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d a = corners[i], b = corners[(i + 1) % 4];
    const int steps = std::max(1, static_cast<int>((b - a).norm() / 0.002));
    for (int k = 0; k <= steps; ++k) {
      best = std::min(best, PointCorridor(a + (b - a) * (double(k) / steps), origin, direction,
                                          half_width));
    }
  }
  return best;
}

ClutterResult GenerateClutter(const SceneSpec& spec, const ClutterSettings& settings, Rng& rng) {
  if (settings.count < 0) throw InputError(StrCat("objects: ", settings.count, " must be >= 0"));
  if (!(settings.clearance >= 0)) {
    throw InputError(StrCat("clearance: ", settings.clearance, " must be >= 0 (metres)"));
  }
  ClutterResult result;
  result.requested = settings.count;
  const Surface& target_surface = spec.surfaces.at(spec.target.surface);
  const Surface& clutter_surface = spec.surfaces.at(spec.clutter.surface);

  // 1. The target: inside its region, clear of the objects the scene file fixes.
  SceneObject target;
  bool target_placed = false;
  for (int attempt = 0; attempt < settings.attempts_per_object && !target_placed; ++attempt) {
    target = DrawTarget(spec, rng);
    const double v = rng.Uniform(-1, 1);
    const double u = rng.Uniform(-1, 1);
    const Eigen::Vector2d xy(u * spec.target.half_size.x(), v * spec.target.half_size.y());
    target.X_WO = Upright(spec.target.centre + xy,
                          target_surface.z + target.shape.half_size.z() + 1e-4,
                          rng.Uniform(-spec.target_yaw, spec.target_yaw));
    if (target.shape.height() > target_surface.max_height) continue;
    if (!FootprintInside(target, target_surface.extent, 0.0)) continue;
    bool clear = true;
    for (const SceneObject& f : spec.fixed_objects) {
      clear = clear && FootprintGap(target, f) >= settings.clearance;
    }
    target_placed = clear && (!settings.accept || settings.accept(target));
  }
  if (!target_placed) {
    throw InputError(StrCat("scene '", spec.id, "': no target fits in the target region ",
                            "(it must lie on surface '", spec.target.surface, "', clear of the ",
                            "fixed objects by the clearance ", settings.clearance, " m)"));
  }
  result.objects.push_back(target);
  for (const SceneObject& f : spec.fixed_objects) result.objects.push_back(f);

  // 2. Clutter: a share in the band between the target and the robot, the rest anywhere in
  // the clutter region; never closer to the target than the clearance.
  const Eigen::Vector2d t = target.X_WO.translation().head<2>();
  const Eigen::Vector2d front = spec.front;
  const Eigen::Vector2d side(-front.y(), front.x());
  for (int i = 0; i < settings.count; ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < settings.attempts_per_object && !placed; ++attempt) {
      SceneObject o;
      o.name = StrCat("clutter_", result.placed);
      if (spec.clutter_shapes.empty()) {
        const Prototype& proto = kClutter[rng.UniformIndex(std::size(kClutter))];
        o.label = proto.label;
        o.shape.kind = proto.kind;
        const double scale = rng.Uniform(0.9, 1.1);
        o.shape.half_size = Vec3(proto.x, proto.y, proto.z) * (scale / 2);
        if (o.shape.height() > clutter_surface.max_height - 0.01) {
          o.shape.half_size.z() = (clutter_surface.max_height - 0.03) / 2;
          if (o.shape.half_size.z() < 0.02) continue;
        }
        o.mass = proto.mass * scale * scale * scale;
      } else {
        const ObjectPrototype& proto =
            spec.clutter_shapes[rng.UniformIndex(spec.clutter_shapes.size())];
        o.label = proto.label;
        o.shape = proto.shape;
        o.mass = proto.mass;
      }
      o.rgb = kClutterColours[rng.UniformIndex(std::size(kClutterColours))];
      Eigen::Vector2d xy;
      if (rng.Uniform01() < settings.front_fraction) {
        // In front of the target, beside the corridor the end effector comes in by.
        const double reach = o.shape.half_size.head<2>().norm();
        const double beside = spec.corridor_half_width > 0
                                  ? spec.corridor_half_width + spec.corridor_clearance + reach
                                  : 0.0;
        const double sign = rng.Bernoulli(0.5) ? 1 : -1;
        const double aside = beside + rng.Uniform(0, 0.12);
        const double ahead =
            rng.Uniform(settings.clearance + reach, settings.clearance + reach + 0.25);
        xy = t + front * ahead + side * (sign * aside);
      } else {
        const double v = rng.Uniform(-1, 1);
        const double u = rng.Uniform(-1, 1);
        xy = spec.clutter.centre +
             Eigen::Vector2d(u * spec.clutter.half_size.x(), v * spec.clutter.half_size.y());
      }
      double yaw = 0;
      if (spec.clutter_yaw < 0) {
        yaw = rng.Uniform(-M_PI, M_PI);
      } else {
        yaw = rng.Bernoulli(0.5) ? 0.0 : M_PI / 2;
        yaw += rng.Uniform(-spec.clutter_yaw, spec.clutter_yaw);
      }
      o.X_WO = Upright(xy, clutter_surface.z + o.shape.half_size.z() + 1e-4, yaw);
      if (!spec.clutter.Contains(xy) || !FootprintInside(o, clutter_surface.extent, 0.0)) continue;
      bool clear = FootprintGap(o, target) >= settings.clearance;
      if (clear && spec.corridor_half_width > 0) {
        clear = CorridorGap(o, t - front * spec.corridor_beyond, front, spec.corridor_half_width) >=
                spec.corridor_clearance;
      }
      for (size_t k = 1; clear && k < result.objects.size(); ++k) {
        clear = FootprintGap(o, result.objects[k]) >= settings.gap;
      }
      if (!clear || (settings.accept && !settings.accept(o))) continue;
      result.objects.push_back(o);
      ++result.placed;
      placed = true;
    }
  }
  return result;
}

}  // namespace jist

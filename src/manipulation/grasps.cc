#include "manipulation/grasps.h"

#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "manipulation/mesh_grasps.h"

namespace jist {
namespace {

struct Direction {
  Vec3 approach;  // into the object
  Vec3 closing;   // the fingers close along it
  Vec3 centre;    // where the TCP goes, object frame
  double width;
};

// Antipodal directions for a two-sided grasp of width 2 * half_width along `closing`, for an
// upright object of half height c whose extent along the approach is half_depth: from the
// side, from above and tilted 45 degrees, with the grasp point chosen so the hand clears the
// object and the support.
void SideTopTilted(const Vec3& closing, const Vec3& side_normal, double c, double top_depth,
                   double half_width, std::vector<Direction>& out) {
  const Vec3 z = Vec3::UnitZ();
  for (const double sign : {1.0, -1.0}) {
    const Vec3 from = sign * side_normal;  // the hand comes from this side
    for (const double h : {0.0, c / 3, 2 * c / 3}) {
      out.push_back({-from, closing, z * h, 2 * half_width});
    }
  }
  out.push_back({-z, closing, z * top_depth, 2 * half_width});
  for (const double sign : {1.0, -1.0}) {
    const Vec3 from = sign * side_normal;
    out.push_back({(-z - from).normalized(), closing, z * (c - 0.03), 2 * half_width});
  }
}

std::vector<Grasp> Parallel(const ObjectShape& s, const GraspGeometry& g) {
  std::vector<Grasp> grasps;
  const double c = s.half_size.z();
  const double top_depth = std::max(c - 0.025, -c + 0.035);
  auto fits = [&](double width) {
    return width + 2 * g.finger_clearance <= g.parallel_open_gap &&
           width >= g.parallel_closed_gap + 0.003;
  };
  std::vector<Direction> directions;
  if (s.kind == ShapeKind::kBox) {
    const Vec3 axes[2] = {Vec3::UnitX(), Vec3::UnitY()};
    for (int k = 0; k < 2; ++k) {
      const double half_width = s.half_size[k];
      const double half_depth = s.half_size[1 - k];
      if (!fits(2 * half_width) || half_depth > g.parallel_housing_behind_tcp - 0.005) continue;
      SideTopTilted(axes[k], axes[1 - k], c, top_depth, half_width, directions);
    }
  } else {
    const double r = s.half_size.x();
    if (fits(2 * r)) {
      for (int i = 0; i < 12; ++i) {  // from the side, every 30 degrees
        const double psi = i * M_PI / 6;
        const Vec3 radial(std::cos(psi), std::sin(psi), 0);
        const Vec3 closing = Vec3::UnitZ().cross(radial);
        for (const double h : {0.0, c / 3, 2 * c / 3}) {
          directions.push_back({-radial, closing, Vec3::UnitZ() * h, 2 * r});
        }
        directions.push_back({(-Vec3::UnitZ() - radial).normalized(), closing,
                              Vec3::UnitZ() * (c - 0.03), 2 * r});
      }
      for (int i = 0; i < 8; ++i) {  // from above, every 22.5 degrees
        const double phi = i * M_PI / 8;
        directions.push_back({-Vec3::UnitZ(), Vec3(std::cos(phi), std::sin(phi), 0),
                              Vec3::UnitZ() * top_depth, 2 * r});
      }
    }
  }
  for (const Direction& d : directions) {
    grasps.push_back({GraspFrame(d.approach, d.closing, d.centre), 0.0, "antipodal", d.width});
  }
  return grasps;
}

std::vector<Grasp> Reflex(const ObjectShape& s, const GraspGeometry& g) {
  std::vector<Grasp> grasps;
  const double c = s.half_size.z();
  const Vec3 z = Vec3::UnitZ();
  // Power grasps close along the TCP's x (fingers on +x, the thumb on -x); the hand is not
  // symmetric, so both senses count. The grasp frame's y is the closing axis of GraspFrame,
  // so build it from x = closing: y = z * x.
  auto power = [&](const Vec3& approach, const Vec3& closing_x, const Vec3& centre, double width) {
    const Vec3 zz = approach.normalized();
    const Vec3 y = zz.cross(closing_x);
    grasps.push_back({GraspFrame(zz, y, centre), 0.0, "power", width});
  };
  const double power_top = std::max(c - (g.reflex_palm_behind_tcp - 0.01),
                                    -c + g.reflex_tips_beyond_tcp + 0.01);
  auto power_set = [&](const Vec3& closing, const Vec3& side_normal, double half_width,
                       double half_depth) {
    if (2 * half_width + 2 * g.finger_clearance > g.reflex_power_max_width) return;
    if (half_depth > g.reflex_palm_behind_tcp - 0.005) return;
    for (const double sense : {1.0, -1.0}) {
      for (const double side : {1.0, -1.0}) {
        power(-side * side_normal, sense * closing, Vec3::Zero(), 2 * half_width);
        power(-side * side_normal, sense * closing, z * (c / 3), 2 * half_width);
      }
      power(-z, sense * closing, z * power_top, 2 * half_width);
    }
  };
  // Pinch grasps: fingers 1 and 2 face each other along the TCP's y and meet at the pinch
  // point; the object's grasp point goes there.
  auto pinch = [&](const Vec3& approach, const Vec3& closing_y, const Vec3& grasp_point,
                   double width) {
    Transform X = GraspFrame(approach, closing_y, Vec3::Zero());
    X.translation() = grasp_point - X.linear() * g.reflex_pinch_point;
    grasps.push_back({X, M_PI / 2, "pinch", width});
  };
  auto pinch_set = [&](const Vec3& closing, double half_width) {
    if (2 * half_width + 2 * g.finger_clearance > g.reflex_pinch_max_width) return;
    pinch(-z, closing, z * (c - 0.02), 2 * half_width);
  };
  if (s.kind == ShapeKind::kBox) {
    const Vec3 axes[2] = {Vec3::UnitX(), Vec3::UnitY()};
    for (int k = 0; k < 2; ++k) {
      power_set(axes[k], axes[1 - k], s.half_size[k], s.half_size[1 - k]);
      pinch_set(axes[k], s.half_size[k]);
    }
  } else {
    const double r = s.half_size.x();
    for (int i = 0; i < 12; ++i) {
      const double psi = i * M_PI / 6;
      const Vec3 radial(std::cos(psi), std::sin(psi), 0);
      const Vec3 closing = z.cross(radial);
      if (2 * r + 2 * g.finger_clearance <= g.reflex_power_max_width) {
        for (const double sense : {1.0, -1.0}) {
          power(-radial, sense * closing, Vec3::Zero(), 2 * r);
          power(-radial, sense * closing, z * (c / 3), 2 * r);
        }
      }
    }
    for (int i = 0; i < 8; ++i) {
      const double phi = i * M_PI / 4;  // the hand is not symmetric: a full turn
      const Vec3 closing(std::cos(phi), std::sin(phi), 0);
      if (2 * r + 2 * g.finger_clearance <= g.reflex_power_max_width) {
        power(-z, closing, z * power_top, 2 * r);
      }
      if (i < 4) pinch_set(closing, r);
    }
  }
  return grasps;
}

std::vector<Grasp> Vacuum(const ObjectShape& s, const GraspGeometry& g) {
  std::vector<Grasp> grasps;
  const Vec3 z = Vec3::UnitZ();
  const double c = s.half_size.z();
  auto face = [&](const Vec3& normal, const Vec3& centre, double extent_a, double extent_b,
                  const std::vector<Vec3>& rolls) {
    if (std::min(extent_a, extent_b) < g.vacuum_cup_diameter) return;
    for (const Vec3& y : rolls) {
      grasps.push_back({GraspFrame(-normal, y, centre + normal * g.vacuum_standoff), 0.0,
                        "suction", 0.0});
    }
  };
  std::vector<Vec3> top_rolls;
  for (int i = 0; i < 4; ++i) {
    top_rolls.emplace_back(std::cos(i * M_PI / 4), std::sin(i * M_PI / 4), 0);
  }
  if (s.kind == ShapeKind::kBox) {
    face(z, z * c, 2 * s.half_size.x(), 2 * s.half_size.y(), top_rolls);
    const Vec3 axes[2] = {Vec3::UnitX(), Vec3::UnitY()};
    for (int k = 0; k < 2; ++k) {
      for (const double sign : {1.0, -1.0}) {
        const Vec3 n = sign * axes[k];
        const Vec3 across = axes[1 - k];
        for (const double h : {0.0, c / 2}) {
          face(n, n * s.half_size[k] + z * h, 2 * s.half_size[1 - k], 2 * (c - std::abs(h)),
               {z, across});
        }
      }
    }
  } else {
    const double r = s.half_size.x();
    face(z, z * c, 2 * r, 2 * r, top_rolls);
    // The curved side, along its normals: the cup seals across a line as wide as the cup.
    if (2 * r >= g.vacuum_cup_diameter) {
      for (int i = 0; i < 12; ++i) {
        const Vec3 n(std::cos(i * M_PI / 6), std::sin(i * M_PI / 6), 0);
        for (const double h : {0.0, c / 2}) {
          grasps.push_back({GraspFrame(-n, z, n * (r + g.vacuum_standoff) + z * h), 0.0,
                            "suction", 0.0});
        }
      }
    }
  }
  return grasps;
}

}  // namespace

Transform GraspFrame(const Vec3& approach, const Vec3& closing, const Vec3& p_OG) {
  return FrameFromZY(approach, closing, p_OG);
}

const char* GripperKindName(GripperKind kind) {
  switch (kind) {
    case GripperKind::kParallel: return "parallel";
    case GripperKind::kReflex: return "reflex";
    case GripperKind::kVacuum: return "vacuum";
  }
  return "?";
}

GripperKind KindOf(const RobotModel& model) {
  if (model.gripper().suction_actuator >= 0) return GripperKind::kVacuum;
  if (model.gripper().preshape_actuator >= 0) return GripperKind::kReflex;
  return GripperKind::kParallel;
}

GraspGeometry GraspGeometryOf(const RobotModel& model) {
  GraspGeometry g;
  const std::vector<double> v = model.CustomNumeric("jist_parallel_geometry");
  if (v.empty()) return g;
  if (v.size() != 4 || *std::min_element(v.begin(), v.end()) < 0 || v[0] <= v[1]) {
    throw InputError(StrCat("end effector '", model.gripper_id(), "': jist_parallel_geometry "
                            "must hold open_gap > closed_gap >= 0, housing_behind_tcp >= 0 and "
                            "pad_half_length >= 0 (m)"));
  }
  g.parallel_open_gap = v[0];
  g.parallel_closed_gap = v[1];
  g.parallel_housing_behind_tcp = v[2];
  g.parallel_pad_half_length = v[3];
  return g;
}

std::vector<Grasp> GenerateGrasps(GripperKind kind, const ObjectShape& shape,
                                  const GraspGeometry& geometry) {
  if (shape.kind == ShapeKind::kMesh) return MeshGrasps(kind, *shape.mesh, geometry);
  switch (kind) {
    case GripperKind::kParallel: return Parallel(shape, geometry);
    case GripperKind::kReflex: return Reflex(shape, geometry);
    case GripperKind::kVacuum: return Vacuum(shape, geometry);
  }
  return {};
}

Transform BackOff(const Transform& X_G, double distance) {
  Transform X = X_G;
  X.translation() -= distance * X_G.linear().col(2);
  return X;
}

}  // namespace jist

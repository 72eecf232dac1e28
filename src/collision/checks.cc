#include "collision/checks.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "collision/convex_intersect.h"
#include "common/check.h"
#include "kinematics/forward.h"

namespace jist {
namespace {

bool SpheresOverlap(const Vec3& a, double ra, const Vec3& b, double rb) {
  const double r = ra + rb;
  return !std::isfinite(r) || (a - b).squaredNorm() < r * r;
}

// A moving geom's bounding sphere against a static geom's world box (tighter than two
// spheres for long boards and walls) and its half-space (a plane's; everything for others).
bool SphereTouchesStatic(const CollisionModel& model, int j, const Vec3& c, double r) {
  const Eigen::Vector4d& h = model.static_halfspaces()[j];
  if (!(h.head<3>().dot(c) - h[3] < r)) return false;
  const Vec3 nearest = c.cwiseMax(model.static_box_lower()[j]).cwiseMin(model.static_box_upper()[j]);
  return (c - nearest).squaredNorm() < r * r;
}

bool Collide(CollisionWorkspace& ws, const CollisionModel::Geom& a, const fcl::Transform3d& X_a,
             const CollisionModel::Geom& b, const fcl::Transform3d& X_b) {
  if (BoxesSeparated(a.box, X_a, b.box, X_b)) return false;
  // Two boxes' local boxes are the boxes themselves, and FCL decides a box pair by the same 15
  // separating axes (boxBox2's return code; the contacts it then builds are unused here, and
  // allocate): not separated above is FCL's "colliding", up to the 1e-9 slack there.
  if (a.type == fcl::GEOM_BOX && b.type == fcl::GEOM_BOX) {
    ++ws.counters.narrowphase;
    return true;
  }
  // Beyond ten times GJK's tolerance, GJK cannot call the pair touching.
  if (SegmentsApart(a.segment, X_a, b.segment, X_b, 10 * ws.request.gjk_tolerance)) return false;
  ++ws.counters.narrowphase;
  // A capsule's or cylinder's axis a millimetre inside a box is a collision GJK would only
  // confirm (its tolerance is a micrometre).
  constexpr double kDeep = 1e-3;
  if ((a.type == fcl::GEOM_BOX && SegmentInsideBox(b.segment, X_b, a.box.half, X_a, kDeep)) ||
      (b.type == fcl::GEOM_BOX && SegmentInsideBox(a.segment, X_a, b.box.half, X_b, kDeep))) {
    return true;
  }
  if (DecidedByGjk(a.type, b.type)) {
    return ConvexIntersect(static_cast<const fcl::ShapeBased&>(*a.shape), X_a,
                           static_cast<const fcl::ShapeBased&>(*b.shape), X_b,
                           ws.request.gjk_tolerance);
  }
  ws.result.clear();
  return fcl::collide(a.shape.get(), X_a, b.shape.get(), X_b, ws.request, ws.result) > 0;
}

// Calls visit(j) for every static geom j whose box (or half-space) the sphere (c, r) meets, as
// SphereTouchesStatic judges; true when a visit returned true (stop).
template <class Visit>
bool ForStaticsNear(const CollisionModel& model, const Vec3& c, double r, Visit&& visit) {
  if (model.static_tree().Query(c, r, visit)) return true;
  for (int j : model.unbounded_statics()) {
    if (SphereTouchesStatic(model, j, c, r) && visit(j)) return true;
  }
  return false;
}

// Moves the arm to q and poses the moving groups' spheres and the attached geoms in the world,
// and the moving geoms: every one, or, with `on_demand` when the folded chain computed the
// frames, none yet (PoseMoving poses each when the broad phase first reaches it; a group far
// from everything is never posed).
void PoseArm(const CollisionModel& model, CollisionWorkspace& ws, const Eigen::Ref<const VecX>& q,
             bool on_demand) {
  const RobotModel& robot = model.robot();
  on_demand = on_demand && !model.chain_geom_index().empty();
  if (on_demand && UpdateFoldedKinematics(robot, ws.kin, q)) {
    std::fill(ws.moving_posed.begin(), ws.moving_posed.end(), 0);
  } else {
    if (!on_demand) UpdateKinematics(robot, ws.kin, q, Frames::kCollision);
    const mjData* d = ws.kin.data.get();
    const auto& moving = model.moving();
    for (size_t i = 0; i < moving.size(); ++i) {
      const int g = moving[i].mj_geom;
      ws.moving_pose[i] = FclTransform(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g);
      ws.moving_centre[i] = ws.moving_pose[i].translation();
    }
    std::fill(ws.moving_posed.begin(), ws.moving_posed.end(), 1);
  }
  const mjData* d = ws.kin.data.get();
  const auto& groups = model.moving_groups();
  for (size_t k = 0; k < groups.size(); ++k) {
    const int b = groups[k].body;
    ws.group_centre[k] =
        Eigen::Map<const Vec3>(d->xpos + 3 * b) +
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b) *
            groups[k].centre;
  }
  if (!model.attached().empty()) {
    const int t = robot.tcp_site();
    const fcl::Transform3d X_WT = FclTransform(d->site_xpos + 3 * t, d->site_xmat + 9 * t);
    for (size_t a = 0; a < model.attached().size(); ++a) {
      ws.attached_pose[a] = X_WT * model.X_TA()[a];
      ws.attached_centre[a] = ws.attached_pose[a].translation();
    }
  }
}

// Poses moving geom i from the folded chain, unless PoseArm or an earlier call did. Forced
// inline: it runs for every candidate pair of a check, mostly to find the geom posed already,
// so a call would cost more than the work it does.
__attribute__((always_inline)) inline void PoseMoving(const CollisionModel& model,
                                                      CollisionWorkspace& ws, int i) {
  if (ws.moving_posed[i]) return;
  Mat3 R;
  Vec3 p;
  ws.kin.chain.GeomFrame(model.chain_geom_index()[i], R, p);
  ws.moving_pose[i].linear() = R;
  ws.moving_pose[i].translation() = p;
  ws.moving_centre[i] = p;
  ws.moving_posed[i] = 1;
}

// Tests every pair at the current poses; stops at the first collision unless `all` collects
// them. Pairs are met group by group (see CollisionModel::MovingGroup), not in the order of
// the pair lists: a pair is tested exactly when its two bounding spheres (a static geom's box)
// meet, as in a loop over every pair.
bool AnyCollision(const CollisionModel& model, CollisionWorkspace& ws,
                  std::vector<std::pair<int, int>>* all) {
  const auto& moving = model.moving();
  const auto& statics = model.statics();
  bool hit = false;
  // Tests one pair behind its spheres; true to stop (a collision, and not all wanted).
  auto test = [&](const CollisionModel::Geom& a, const fcl::Transform3d& X_a,
                  const CollisionModel::Geom& b, const fcl::Transform3d& X_b) {
    if (!Collide(ws, a, X_a, b, X_b)) return false;
    if (all == nullptr) return true;
    all->emplace_back(a.mj_geom, b.mj_geom);
    hit = true;
    return false;
  };
  // The arm against the world: each group's sphere finds the static geoms near it, and only
  // those meet the group's geoms, each behind its own sphere.
  const auto& groups = model.moving_groups();
  const auto& group_geoms = model.group_geoms();
  for (size_t g = 0; g < groups.size(); ++g) {
    const CollisionModel::MovingGroup& group = groups[g];
    auto near_static = [&](int j) {
      for (int k = group.begin; k < group.end; ++k) {
        const int i = group_geoms[k];
        if (!model.IsMovingStaticPair(i, j)) continue;
        PoseMoving(model, ws, i);
        if (SphereTouchesStatic(model, j, ws.moving_centre[i], moving[i].rbound) &&
            test(moving[i], ws.moving_pose[i], statics[j], model.static_poses()[j])) {
          return true;
        }
      }
      return false;
    };
    if (ForStaticsNear(model, ws.group_centre[g], group.radius, near_static)) return true;
  }
  // The arm against itself, group pair by group pair.
  const auto& by_group = model.self_pairs_by_group();
  for (const CollisionModel::GroupPair& gp : model.self_group_pairs()) {
    if (!SpheresOverlap(ws.group_centre[gp.a], groups[gp.a].radius, ws.group_centre[gp.b],
                        groups[gp.b].radius)) {
      continue;
    }
    for (int p = gp.begin; p < gp.end; ++p) {
      const int i = by_group[p].a, j = by_group[p].b;
      PoseMoving(model, ws, i);
      PoseMoving(model, ws, j);
      if (SpheresOverlap(ws.moving_centre[i], moving[i].rbound, ws.moving_centre[j],
                         moving[j].rbound) &&
          test(moving[i], ws.moving_pose[i], moving[j], ws.moving_pose[j])) {
        return true;
      }
    }
  }
  // The held object against the world and the arm.
  const auto& attached = model.attached();
  for (size_t a = 0; a < attached.size(); ++a) {
    auto near_static = [&](int j) {
      return model.IsAttachedStaticPair(static_cast<int>(a), j) &&
             test(attached[a], ws.attached_pose[a], statics[j], model.static_poses()[j]);
    };
    if (ForStaticsNear(model, ws.attached_centre[a], attached[a].rbound, near_static)) return true;
  }
  for (const auto& [a, i] : model.attached_moving_pairs()) {
    PoseMoving(model, ws, i);
    if (SpheresOverlap(ws.attached_centre[a], attached[a].rbound, ws.moving_centre[i],
                       moving[i].rbound) &&
        test(attached[a], ws.attached_pose[a], moving[i], ws.moving_pose[i])) {
      return true;
    }
  }
  return hit;
}

}  // namespace

bool ConfigurationFree(const CollisionModel& model, CollisionWorkspace& ws,
                       const Eigen::Ref<const VecX>& q) {
  ++ws.counters.configurations;
  PoseArm(model, ws, q, true);
  return !AnyCollision(model, ws, nullptr);
}

bool MotionFree(const CollisionModel& model, CollisionWorkspace& ws,
                const Eigen::Ref<const VecX>& a, const Eigen::Ref<const VecX>& b, double resolution,
                bool check_start) {
  JIST_DEMAND(resolution > 0, "motion resolution must be positive");
  ++ws.counters.motions;
  if (check_start && !ConfigurationFree(model, ws, a)) return false;
  if (!ConfigurationFree(model, ws, b)) return false;
  return MotionInteriorFree(model, ws, a, b, resolution);
}

bool MotionInteriorFree(const CollisionModel& model, CollisionWorkspace& ws,
                        const Eigen::Ref<const VecX>& a, const Eigen::Ref<const VecX>& b,
                        double resolution) {
  JIST_DEMAND(resolution > 0, "motion resolution must be positive");
  const double largest = (b - a).cwiseAbs().maxCoeff();
  const int steps = std::max(1, static_cast<int>(std::ceil(largest / resolution)));
  int stride = 1;
  while (stride < steps) stride *= 2;
  VecX& q = ws.q_scratch;
  for (; stride >= 1; stride /= 2) {
    for (int i = stride; i < steps; i += 2 * stride) {
      q = a + (b - a) * (static_cast<double>(i) / steps);  // no allocation: q is sized
      if (!ConfigurationFree(model, ws, q)) return false;
    }
  }
  return true;
}

namespace {

// Whether the end effector (and held object) at X (its TCP pose) touches static geom j: each
// flying geom is posed (in the moving- or attached-geom slots: this query owns them now) only
// when a static geom near it needs its own sphere test. Reset ws.flying_posed per pose.
bool GripperHitsStatic(const CollisionModel& model, CollisionWorkspace& ws,
                       const fcl::Transform3d& X, int j) {
  const auto& moving = model.moving();
  const auto& attached = model.attached();
  const auto& gripper = model.gripper_geoms();
  const int num_gripper = static_cast<int>(gripper.size());
  const std::vector<int>& pairs = model.flying_pairs();
  for (int p = model.flying_begin(j); p < model.flying_begin(j + 1); ++p) {
    const int f = pairs[p];
    const bool held = f >= num_gripper;
    const CollisionModel::Geom& geom = held ? attached[f - num_gripper] : moving[gripper[f]];
    fcl::Transform3d& pose = held ? ws.attached_pose[f - num_gripper] : ws.moving_pose[gripper[f]];
    Vec3& centre = held ? ws.attached_centre[f - num_gripper] : ws.moving_centre[gripper[f]];
    if (!ws.flying_posed[f]) {
      pose = X * (held ? model.X_TA()[f - num_gripper] : model.X_TG()[f]);
      centre = pose.translation();
      ws.flying_posed[f] = 1;
    }
    if (!SphereTouchesStatic(model, j, centre, geom.rbound)) continue;
    if (Collide(ws, geom, pose, model.statics()[j], model.static_poses()[j])) return true;
  }
  return false;
}

}  // namespace

bool GripperPoseFree(const CollisionModel& model, CollisionWorkspace& ws, const Transform& X_WT) {
  ++ws.counters.gripper_poses;
  const fcl::Transform3d X = FclTransform(X_WT);
  // Static geoms outside the sphere around the whole end effector are skipped at once.
  std::fill(ws.flying_posed.begin(), ws.flying_posed.end(), 0);
  const Vec3 flying_centre = X_WT * model.flying_centre_tcp();
  return !ForStaticsNear(model, flying_centre, model.flying_radius(),
                         [&](int j) { return GripperHitsStatic(model, ws, X, j); });
}

int GripperPosesColliding(const CollisionModel& model, CollisionWorkspace& ws,
                          const Transform* X_WT, int count) {
  if (count <= 0) return 0;
  // One broad-phase query for all the poses: the statics near a sphere holding every pose's
  // end-effector sphere. Each pose then tests only those, with its own sphere, which passes
  // exactly the statics its own query would have found.
  Vec3 lower = X_WT[0] * model.flying_centre_tcp(), upper = lower;
  for (int i = 1; i < count; ++i) {
    const Vec3 c = X_WT[i] * model.flying_centre_tcp();
    lower = lower.cwiseMin(c);
    upper = upper.cwiseMax(c);
  }
  const Vec3 sweep_centre = 0.5 * (lower + upper);
  const double sweep_radius = 0.5 * (upper - lower).norm() + model.flying_radius();
  std::vector<int>& near = ws.near_statics;
  near.clear();
  ForStaticsNear(model, sweep_centre, sweep_radius, [&](int j) {
    near.push_back(j);
    return false;
  });
  ws.counters.gripper_poses += count;
  if (near.empty()) return 0;
  int colliding = 0;
  for (int i = 0; i < count; ++i) {
    const fcl::Transform3d X = FclTransform(X_WT[i]);
    std::fill(ws.flying_posed.begin(), ws.flying_posed.end(), 0);
    const Vec3 c = X_WT[i] * model.flying_centre_tcp();
    for (const int j : near) {
      if (SphereTouchesStatic(model, j, c, model.flying_radius()) &&
          GripperHitsStatic(model, ws, X, j)) {
        ++colliding;
        break;
      }
    }
  }
  return colliding;
}

double Clearance(const CollisionModel& model, CollisionWorkspace& ws, const VecX& q) {
  PoseArm(model, ws, q, false);
  if (AnyCollision(model, ws, nullptr)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  auto measure = [&](const CollisionModel::Geom& a, const fcl::Transform3d& X_a, const Vec3& c_a,
                     const CollisionModel::Geom& b, const fcl::Transform3d& X_b, const Vec3& c_b) {
    // Bounding spheres bound the distance from below: skip pairs that cannot beat the best.
    const double lower = (c_a - c_b).norm() - a.rbound - b.rbound;
    if (std::isfinite(lower) && lower >= best) return;
    ws.distance_result.clear();
    ++ws.counters.narrowphase;
    const double d = fcl::distance(a.shape.get(), X_a, b.shape.get(), X_b, ws.distance_request,
                                   ws.distance_result);
    best = std::min(best, std::max(0.0, d));
  };
  for (const auto& [i, j] : model.moving_static_pairs()) {
    measure(model.moving()[i], ws.moving_pose[i], ws.moving_centre[i], model.statics()[j],
            model.static_poses()[j], model.static_centres()[j]);
  }
  for (const auto& [a, j] : model.attached_static_pairs()) {
    measure(model.attached()[a], ws.attached_pose[a], ws.attached_centre[a], model.statics()[j],
            model.static_poses()[j], model.static_centres()[j]);
  }
  return best;
}

std::vector<std::pair<int, int>> MovedBodyContacts(const CollisionModel& model,
                                                   CollisionWorkspace& ws, int body,
                                                   const Transform& X_delta) {
  const mjModel* m = model.robot().mj();
  const auto& statics = model.statics();
  std::vector<std::pair<int, int>> out;
  for (size_t k = 0; k < statics.size(); ++k) {
    const CollisionModel::Geom& a = statics[k];
    if (m->geom_bodyid[a.mj_geom] != body) continue;
    const fcl::Transform3d X_a = X_delta * model.static_poses()[k];
    auto near_static = [&](int j) {
      const CollisionModel::Geom& b = statics[j];
      if (m->geom_bodyid[b.mj_geom] != body &&
          !CollisionModel::MujocoFilters(m, a.mj_geom, b.mj_geom) &&
          Collide(ws, a, X_a, b, model.static_poses()[j])) {
        out.emplace_back(a.mj_geom, b.mj_geom);
      }
      return false;
    };
    ForStaticsNear(model, X_a.translation(), a.rbound, near_static);
  }
  return out;
}

std::vector<std::pair<int, int>> CollidingGeomPairs(const CollisionModel& model,
                                                    CollisionWorkspace& ws, const VecX& q) {
  PoseArm(model, ws, q, false);
  std::vector<std::pair<int, int>> out;
  AnyCollision(model, ws, &out);
  return out;
}

}  // namespace jist

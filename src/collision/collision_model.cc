#include "collision/collision_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/check.h"
#include "kinematics/forward.h"

namespace jist {
namespace {

bool IsCollisionGeom(const mjModel* m, int g) {
  return m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0;
}

double BoundingRadius(const mjModel* m, int g) {
  if (m->geom_type[g] == mjGEOM_PLANE) return std::numeric_limits<double>::infinity();
  return m->geom_rbound[g];
}

Transform GeomPose(const mjData* d, int g) {
  return TransformFromPosMat(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g);
}

// Half extents of the world-aligned box around a geom turned by R (exact for primitives).
Vec3 WorldHalfExtents(const mjModel* m, int g, const Mat3& R) {
  const double* s = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX:
      return R.cwiseAbs() * Vec3(s[0], s[1], s[2]);
    case mjGEOM_SPHERE:
      return Vec3::Constant(s[0]);
    case mjGEOM_CAPSULE:
      return R.col(2).cwiseAbs() * s[1] + Vec3::Constant(s[0]);
    case mjGEOM_CYLINDER: {
      const Vec3 a = R.col(2);
      return a.cwiseAbs() * s[1] + s[0] * (Vec3::Ones() - a.cwiseProduct(a)).cwiseMax(0).cwiseSqrt();
    }
    case mjGEOM_ELLIPSOID:
      return (R * Vec3(s[0], s[1], s[2]).asDiagonal()).rowwise().norm();
    default:
      return Vec3::Constant(m->geom_rbound[g]);
  }
}

bool Excluded(const mjModel* m, int b1, int b2) {
  // MuJoCo's signature: (body1 << 16) + body2, the lower id first.
  const int s1 = (b1 << 16) + b2;
  const int s2 = (b2 << 16) + b1;
  for (int i = 0; i < m->nexclude; ++i) {
    if (m->exclude_signature[i] == s1 || m->exclude_signature[i] == s2) return true;
  }
  return false;
}

// Whether a planning joint moves one body relative to the other: one sits on a body of the
// paths from either up to their common ancestor.
bool PlanningJointBetween(const RobotModel& robot, int b1, int b2) {
  const mjModel* m = robot.mj();
  auto depth = [m](int b) {
    int k = 0;
    for (; b > 0; b = m->body_parentid[b]) ++k;
    return k;
  };
  std::vector<bool> on_path(m->nbody, false);
  int d1 = depth(b1), d2 = depth(b2);
  while (b1 != b2) {
    if (d1 >= d2) {
      on_path[b1] = true;
      b1 = m->body_parentid[b1];
      --d1;
    } else {
      on_path[b2] = true;
      b2 = m->body_parentid[b2];
      --d2;
    }
  }
  for (int j : robot.joint_ids()) {
    if (on_path[m->jnt_bodyid[j]]) return true;
  }
  return false;
}

}  // namespace

bool CollisionModel::MujocoFilters(const mjModel* m, int g1, int g2) {
  // contype / conaffinity compatibility.
  if (!(m->geom_contype[g1] & m->geom_conaffinity[g2]) &&
      !(m->geom_contype[g2] & m->geom_conaffinity[g1])) {
    return true;
  }
  const int b1 = m->geom_bodyid[g1];
  const int b2 = m->geom_bodyid[g2];
  // Bodies welded together (no joint between them) never collide.
  const int w1 = m->body_weldid[b1];
  const int w2 = m->body_weldid[b2];
  if (w1 == w2) return true;
  // Parent and child, unless the parent is the world.
  const bool filter_parent = !(m->opt.disableflags & mjDSBL_FILTERPARENT);
  if (filter_parent && w1 != 0 && w2 != 0) {
    const int p1 = m->body_weldid[m->body_parentid[w1]];
    const int p2 = m->body_weldid[m->body_parentid[w2]];
    if (w1 == p2 || w2 == p1) return true;
  }
  return Excluded(m, b1, b2);
}

CollisionModel::CollisionModel(RobotModelPtr robot, const CollisionSetup& setup)
    : robot_(std::move(robot)), setup_(setup) {
  const mjModel* m = robot_->mj();
  if (setup_.reference_qpos.size() == 0) setup_.reference_qpos = robot_->KeyframeQpos("home");
  if (setup_.reference_qpos.size() != m->nq) {
    throw InputError(StrCat("collision setup: reference_qpos has ", setup_.reference_qpos.size(),
                            " values, the model has nq = ", m->nq));
  }
  if (!setup_.reference_qpos.allFinite()) {
    throw InputError("collision setup: reference_qpos has a non-finite value");
  }
  const int attached = setup_.attached_body;
  if (attached >= m->nbody || attached == 0 ||
      (attached > 0 && robot_->BodyMovesWithArm(attached))) {
    throw InputError(StrCat("collision setup: attached_body ", attached,
                            " must be a free object (not the world or the robot)"));
  }

  // Pose everything at the reference state.
  MjDataPtr d(mj_makeData(robot_->kinematics_mj()));
  mju_copy(d->qpos, setup_.reference_qpos.data(), m->nq);
  mj_kinematics(robot_->kinematics_mj(), d.get());
  const Transform X_WT = TransformFromPosMat(d->site_xpos + 3 * robot_->tcp_site(),
                                             d->site_xmat + 9 * robot_->tcp_site());
  const Transform X_TW = X_WT.inverse();

  // Sort the collision geoms: moving with the arm, attached, or static.
  for (int g = 0; g < m->ngeom; ++g) {
    if (!IsCollisionGeom(m, g)) continue;
    const int body = m->geom_bodyid[g];
    Geom geom;
    geom.mj_geom = g;
    geom.shape = MakeFclShape(m, g);
    geom.rbound = BoundingRadius(m, g);
    geom.box = LocalBoxOf(*geom.shape);
    geom.type = geom.shape->getNodeType();
    geom.segment = SegmentOf(*geom.shape);
    if (robot_->BodyMovesWithArm(body)) {
      if (robot_->BodyIsGripper(body)) {
        gripper_geoms_.push_back(static_cast<int>(moving_.size()));
        X_TG_.push_back(FclTransform(X_TW * GeomPose(d.get(), g)));
      }
      moving_.push_back(geom);
    } else if (attached > 0 && body == attached) {
      const Transform X_WA_geom = GeomPose(d.get(), g);
      const Transform X_WB = TransformFromPosMat(d->xpos + 3 * body, d->xmat + 9 * body);
      X_TA_.push_back(FclTransform(setup_.X_TO * X_WB.inverse() * X_WA_geom));
      attached_.push_back(geom);
    } else {
      statics_.push_back(geom);
      const Transform X = GeomPose(d.get(), g);
      static_poses_.push_back(FclTransform(X));
      static_centres_.push_back(X.translation());
      constexpr double kInf = std::numeric_limits<double>::infinity();
      if (m->geom_type[g] == mjGEOM_PLANE) {
        // The half-space below the plane (the FCL shape's z <= 0); its box is unbounded.
        static_lower_.push_back(Vec3::Constant(-kInf));
        static_upper_.push_back(Vec3::Constant(kInf));
        const Vec3 normal = X.linear().col(2);
        static_halfspaces_.emplace_back(normal.x(), normal.y(), normal.z(),
                                        normal.dot(X.translation()));
      } else {
        const Vec3 half = WorldHalfExtents(m, g, X.linear());
        static_lower_.push_back(X.translation() - half);
        static_upper_.push_back(X.translation() + half);
        static_halfspaces_.emplace_back(0, 0, 0, kInf);
      }
    }
  }

  // Where the folded chain keeps each moving geom (its geoms are the robot's moving collision
  // geoms); none when one is missing, and the checks then read every geom from MuJoCo's data.
  const std::vector<int>& chain_geoms = robot_->moving_collision_geoms();
  for (const Geom& geom : moving_) {
    const auto it = std::find(chain_geoms.begin(), chain_geoms.end(), geom.mj_geom);
    if (it == chain_geoms.end()) {
      chain_geom_index_.clear();
      break;
    }
    chain_geom_index_.push_back(static_cast<int>(it - chain_geoms.begin()));
  }

  // Pairs, filtered as MuJoCo would.
  for (int i = 0; i < static_cast<int>(moving_.size()); ++i) {
    for (int j = 0; j < static_cast<int>(statics_.size()); ++j) {
      if (!MujocoFilters(m, moving_[i].mj_geom, statics_[j].mj_geom)) moving_static_.push_back({i, j});
    }
    for (int j = i + 1; j < static_cast<int>(moving_.size()); ++j) {
      const int g1 = moving_[i].mj_geom, g2 = moving_[j].mj_geom;
      if (MujocoFilters(m, g1, g2)) continue;
      if (!PlanningJointBetween(*robot_, m->geom_bodyid[g1], m->geom_bodyid[g2])) {
        fcl::CollisionRequestd request(1, false);
        request.gjk_solver_type = fcl::GST_INDEP;
        fcl::CollisionResultd result;
        if (fcl::collide(moving_[i].shape.get(), FclTransform(GeomPose(d.get(), g1)),
                         moving_[j].shape.get(), FclTransform(GeomPose(d.get(), g2)), request,
                         result) == 0) {
          ++rigid_free_pairs_;
          continue;
        }
      }
      self_.push_back({i, j});
    }
  }
  // The free-flying end effector meets every static geom it could touch (contype/conaffinity
  // only: flying alone, it has no parent).
  auto compatible = [m](int g1, int g2) {
    return (m->geom_contype[g1] & m->geom_conaffinity[g2]) ||
           (m->geom_contype[g2] & m->geom_conaffinity[g1]);
  };
  for (int k = 0; k < static_cast<int>(gripper_geoms_.size()); ++k) {
    for (int j = 0; j < static_cast<int>(statics_.size()); ++j) {
      if (robot_->BodyMovesWithArm(m->geom_bodyid[statics_[j].mj_geom])) continue;
      if (compatible(moving_[gripper_geoms_[k]].mj_geom, statics_[j].mj_geom)) {
        gripper_static_.push_back({k, j});
      }
    }
  }
  // The attached body against the world and the arm, but not the hand holding it.
  for (int a = 0; a < static_cast<int>(attached_.size()); ++a) {
    for (int j = 0; j < static_cast<int>(statics_.size()); ++j) {
      if (compatible(attached_[a].mj_geom, statics_[j].mj_geom)) attached_static_.push_back({a, j});
    }
    for (int i = 0; i < static_cast<int>(moving_.size()); ++i) {
      if (robot_->BodyIsGripper(m->geom_bodyid[moving_[i].mj_geom])) continue;
      if (compatible(attached_[a].mj_geom, moving_[i].mj_geom)) attached_moving_.push_back({a, i});
    }
  }
  // The flying geoms' pairs grouped by static geom (a counting sort, keeping their order).
  flying_offsets_.assign(statics_.size() + 1, 0);
  for (const Pair& p : gripper_static_) ++flying_offsets_[p.b + 1];
  for (const Pair& p : attached_static_) ++flying_offsets_[p.b + 1];
  for (size_t j = 0; j < statics_.size(); ++j) flying_offsets_[j + 1] += flying_offsets_[j];
  flying_pairs_.resize(flying_offsets_.back());
  std::vector<int> fill(flying_offsets_.begin(), flying_offsets_.end() - 1);
  for (const Pair& p : gripper_static_) flying_pairs_[fill[p.b]++] = p.a;
  for (const Pair& p : attached_static_) {
    flying_pairs_[fill[p.b]++] = static_cast<int>(gripper_geoms_.size()) + p.a;
  }
  // The pair table, and the static boxes in a tree (planes, unbounded, beside it).
  moving_static_table_.assign(moving_.size() * statics_.size(), 0);
  for (const Pair& p : moving_static_) moving_static_table_[p.a * statics_.size() + p.b] = 1;
  {
    std::vector<Vec3> lower, upper;
    std::vector<int> ids;
    for (int j = 0; j < static_cast<int>(statics_.size()); ++j) {
      if (static_lower_[j].allFinite() && static_upper_[j].allFinite()) {
        lower.push_back(static_lower_[j]);
        upper.push_back(static_upper_[j]);
        ids.push_back(j);
      } else {
        unbounded_statics_.push_back(j);
      }
    }
    static_tree_ = BoxTree(lower, upper, ids);
  }
  // The moving groups: each geom goes with the body of the nearest planning joint above it.
  {
    std::vector<bool> has_planning_joint(m->nbody, false);
    for (int j : robot_->joint_ids()) has_planning_joint[m->jnt_bodyid[j]] = true;
    auto anchor = [&](int b) {
      while (!has_planning_joint[b] && b > 0) b = m->body_parentid[b];
      return b;
    };
    std::vector<int> bodies;  // in order of first appearance
    std::vector<std::vector<int>> members;
    for (int i = 0; i < static_cast<int>(moving_.size()); ++i) {
      const int a = anchor(m->geom_bodyid[moving_[i].mj_geom]);
      auto it = std::find(bodies.begin(), bodies.end(), a);
      if (it == bodies.end()) {
        bodies.push_back(a);
        members.emplace_back();
        it = bodies.end() - 1;
      }
      members[it - bodies.begin()].push_back(i);
    }
    for (size_t k = 0; k < bodies.size(); ++k) {
      const int a = bodies[k];
      const Transform X_AW =
          TransformFromPosMat(d->xpos + 3 * a, d->xmat + 9 * a).inverse();
      MovingGroup group;
      group.body = a;
      group.begin = static_cast<int>(group_geoms_.size());
      std::vector<Vec3> centres;
      for (int i : members[k]) {
        group_geoms_.push_back(i);
        centres.push_back(X_AW * GeomPose(d.get(), moving_[i].mj_geom).translation());
        group.centre += centres.back() / static_cast<double>(members[k].size());
      }
      group.end = static_cast<int>(group_geoms_.size());
      for (size_t e = 0; e < centres.size(); ++e) {
        group.radius = std::max(group.radius, (centres[e] - group.centre).norm() +
                                                  moving_[members[k][e]].rbound);
      }
      // Rounded up, as the flying sphere's below, so that containment survives rounding.
      group.radius = group.radius * (1 + 1e-9) + 1e-12;
      moving_groups_.push_back(group);
    }
    // The self pairs by group pair (a counting sort over the pairs' group pairs).
    std::vector<int> group_of(moving_.size());
    for (size_t k = 0; k < moving_groups_.size(); ++k) {
      for (int e = moving_groups_[k].begin; e < moving_groups_[k].end; ++e) {
        group_of[group_geoms_[e]] = static_cast<int>(k);
      }
    }
    const int num_groups = static_cast<int>(moving_groups_.size());
    std::vector<std::vector<Pair>> buckets(num_groups * num_groups);
    for (const Pair& p : self_) {
      const int ga = std::min(group_of[p.a], group_of[p.b]);
      const int gb = std::max(group_of[p.a], group_of[p.b]);
      buckets[ga * num_groups + gb].push_back(p);
    }
    for (int ga = 0; ga < num_groups; ++ga) {
      for (int gb = ga; gb < num_groups; ++gb) {
        const auto& bucket = buckets[ga * num_groups + gb];
        if (bucket.empty()) continue;
        const int begin = static_cast<int>(self_by_group_.size());
        self_by_group_.insert(self_by_group_.end(), bucket.begin(), bucket.end());
        self_group_pairs_.push_back({ga, gb, begin, static_cast<int>(self_by_group_.size())});
      }
    }
  }
  attached_static_table_.assign(attached_.size() * statics_.size(), 0);
  for (const Pair& p : attached_static_) attached_static_table_[p.a * statics_.size() + p.b] = 1;
  // The flying sphere, about the mean of the geoms' centres. Its radius is rounded up by a
  // relative 1e-9, so that containment survives the rounding of the poses.
  std::vector<std::pair<Vec3, double>> spheres;
  for (size_t k = 0; k < gripper_geoms_.size(); ++k) {
    spheres.emplace_back(X_TG_[k].translation(), moving_[gripper_geoms_[k]].rbound);
  }
  for (size_t a = 0; a < attached_.size(); ++a) spheres.emplace_back(X_TA_[a].translation(), attached_[a].rbound);
  if (!spheres.empty()) {
    for (const auto& [c, r] : spheres) flying_centre_ += c / static_cast<double>(spheres.size());
    for (const auto& [c, r] : spheres) flying_radius_ = std::max(flying_radius_, (c - flying_centre_).norm() + r);
    flying_radius_ = flying_radius_ * (1 + 1e-9) + 1e-12;
  }
}

CollisionWorkspace::CollisionWorkspace(const CollisionModel& model)
    : kin(model.robot()),
      moving_pose(model.moving().size(), fcl::Transform3d::Identity()),
      moving_centre(model.moving().size(), Vec3::Zero()),
      moving_posed(model.moving().size(), 1),
      attached_pose(model.attached().size(), fcl::Transform3d::Identity()),
      attached_centre(model.attached().size(), Vec3::Zero()),
      flying_posed(model.gripper_geoms().size() + model.attached().size(), 0),
      group_centre(model.moving_groups().size(), Vec3::Zero()),
      request(1, false),
      q_scratch(model.robot().num_joints()) {
  // Start from the reference state: the joints the planner does not move stay there.
  const VecX& qpos = model.setup().reference_qpos;
  mju_copy(kin.data->qpos, qpos.data(), model.robot().mj()->nq);
  UpdateAllKinematics(model.robot(), kin);
  request.gjk_solver_type = fcl::GST_INDEP;
  distance_request.gjk_solver_type = fcl::GST_INDEP;
  distance_request.enable_nearest_points = false;
}

}  // namespace jist

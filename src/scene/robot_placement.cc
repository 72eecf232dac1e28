#include "scene/robot_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "collision/shapes.h"
#include "common/check.h"
#include "common/rng.h"
#include "kinematics/forward.h"
#include "kinematics/steering.h"
#include "model/catalog.h"
#include "model/compose.h"
#include "model/mujoco_load.h"
#include "model/robot_model.h"
#include "model/spec_tools.h"

namespace jist {
namespace {

// The rule's constants (robot_placement.h, scenes/README.md).
constexpr int kReachSamples = 500;
constexpr uint64_t kReachSeed = 20180521;
constexpr double kShoulderAboveSurface = 0.25;  // x reach
constexpr double kBinHeight = 0.5;              // x reach: a lower ceiling makes a bin
constexpr double kFirstDistance = 0.55;         // x reach
constexpr double kMaxDistance = 0.95;           // x reach
constexpr double kStep = 0.02;                  // m
// m: the stands beside the line along front, tried when none on it passes.
const std::vector<double> kSideSteps = {-0.06, 0.06, -0.12, 0.12, -0.18, 0.18};
constexpr double kClearance = 0.02;             // m
constexpr double kAboveSurface = 0.05;          // m: the target's and the place's centre height
constexpr double kMinPedestalHalfSize = 0.1;    // m
// m: the probes' hand first this far back along the approach, then at the grasp: a stand
// where the arm has room to come straight in, not one where it just reaches the grasp.
constexpr double kStraightIn = 0.12;
constexpr double kAboveTop = 0.15;              // m: the probe from above, over the surface
constexpr double kFrontProbeHeight = 0.08;      // m: the probe from the front, over the surface
constexpr double kSameDirection = 0.996;        // cos 5 degrees
// rad: the probes' hand pitched down, tried when no stand passes with the hand level: an arm
// whose wrist stands off the tool's axis (a UR's) fits into a low bin only so.
constexpr double kPitchedDown = 20 * M_PI / 180;
constexpr double kLift = 0.10;                  // m: the probes' lift after the grasp
constexpr double kMinLift = 0.05;               // m: or this, under a bin's ceiling
constexpr int kProbeAttempts = 32;              // IK starts per probe: home, then random

struct PosedShape {
  FclShape shape;
  fcl::Transform3d X;  // in the robot's base frame for the robot, the world for the scene
};

// A TCP pose with its z along `approach` and its y horizontal.
Transform ApproachPose(const Vec3& p, const Vec3& approach) {
  const Vec3 y = Vec3::UnitZ().cross(approach.normalized());
  return FrameFromZY(approach, y.norm() < 1e-6 ? Vec3(Vec3::UnitY()) : y, p);
}

// The rule, searched.
RobotPlacement FindPlacement(const SceneSpec& spec, const PlacementRequest& request,
                             std::vector<std::string>* notes) {
  // The robot alone, its base at the origin.
  CompositionRequest c;
  c.robot = request.robot;
  c.gripper = request.gripper;
  c.arm = request.arm;
  c.flange = request.flange;
  c.add_floor = false;
  const ComposedModel composed = Compose(c);
  const RobotModelPtr robot = RobotModel::FromComposition(composed);
  const mjModel* m = robot->mj();

  // Shoulder, home direction and reach.
  Workspace ws(*robot);
  const VecX home = robot->ArmConfiguration(robot->KeyframeQpos("home"));
  UpdateKinematics(*robot, ws, home);
  const int j0 = robot->joint_ids().front();
  const Vec3 shoulder(ws.data->xanchor[3 * j0], ws.data->xanchor[3 * j0 + 1],
                      ws.data->xanchor[3 * j0 + 2]);
  const Vec3 home_tcp = TcpPose(*robot, ws).translation() - shoulder;
  Rng rng(kReachSeed);
  double reach = 0;
  VecX q(robot->num_joints());
  for (int s = 0; s < kReachSamples; ++s) {
    for (int i = 0; i < robot->num_joints(); ++i) {
      q[i] = rng.Uniform(robot->lower()[i], robot->upper()[i]);
    }
    UpdateKinematics(*robot, ws, q);
    reach = std::max(reach, (TcpPose(*robot, ws).translation() - shoulder).norm());
  }

  // The robot's collision geoms at home, and its footprint.
  MjDataPtr d(mj_makeData(m));
  mj_resetDataKeyframe(m, d.get(), mj_name2id(m, mjOBJ_KEY, "home"));
  mj_kinematics(m, d.get());
  std::vector<PosedShape> robot_shapes;
  double footprint = kMinPedestalHalfSize;
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (b == 0) continue;
    if (!robot->BodyMovesWithArm(b)) {
      const double r = std::hypot(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1]) + m->geom_rbound[g];
      if (d->geom_xpos[3 * g + 2] - m->geom_rbound[g] < 0.05) footprint = std::max(footprint, r);
    }
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
    robot_shapes.push_back({MakeFclShape(m, g), FclTransform(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g)});
  }
  footprint = std::min(footprint, 0.4);

  // The scene's static geometry.
  const MjModelPtr scene_model = LoadModelFromXml(SceneMjcfText(spec), spec.mjcf.string());
  const mjModel* sm = scene_model.get();
  MjDataPtr sd(mj_makeData(sm));
  mj_kinematics(sm, sd.get());
  std::vector<PosedShape> scene_shapes;
  for (int g = 0; g < sm->ngeom; ++g) {
    if (sm->geom_type[g] == mjGEOM_PLANE) continue;
    if (sm->geom_contype[g] == 0 && sm->geom_conaffinity[g] == 0) continue;
    scene_shapes.push_back({MakeFclShape(sm, g), FclTransform(sd->geom_xpos + 3 * g, sd->geom_xmat + 9 * g)});
  }

  // Turn, height and distance.
  const Vec3 target(spec.target.centre.x(), spec.target.centre.y(),
                    spec.surfaces.at(spec.target.surface).z + kAboveSurface);
  const Eigen::Vector2d front = spec.front.normalized();
  double facing = std::atan2(-front.y(), -front.x());
  if (std::hypot(home_tcp.x(), home_tcp.y()) > 0.01) {
    facing -= std::atan2(home_tcp.y(), home_tcp.x());
  }
  // Over an open surface the shoulder stands above it, to reach down; into a bin (a surface
  // with a ceiling lower than half the reach) level with the front probe first, to reach in,
  // then above it as over an open surface.
  const Surface& target_surface = spec.surfaces.at(spec.target.surface);
  std::vector<double> shoulder_heights;
  if (target_surface.max_height < kBinHeight * reach) shoulder_heights.push_back(kFrontProbeHeight);
  shoulder_heights.push_back(kShoulderAboveSurface * reach);
  double base_z = 0;
  std::shared_ptr<fcl::Boxd> pedestal;
  auto clear = [&](const Transform& X_WB) {
    fcl::DistanceRequestd dreq;
    fcl::DistanceResultd dres;
    const fcl::Transform3d X = FclTransform(X_WB);
    fcl::Transform3d X_ped = fcl::Transform3d::Identity();
    X_ped.translation() << X_WB.translation().x(), X_WB.translation().y(), base_z / 2;
    for (const PosedShape& s : scene_shapes) {
      for (const PosedShape& r : robot_shapes) {
        dres.clear();
        if (fcl::distance(r.shape.get(), X * r.X, s.shape.get(), s.X, dreq, dres) < kClearance) {
          return false;
        }
      }
      if (pedestal) {
        dres.clear();
        if (fcl::distance(pedestal.get(), X_ped, s.shape.get(), s.X, dreq, dres) < kClearance) {
          return false;
        }
      }
    }
    return true;
  };

  // The arm reaches a region when, standing at X_WB, it has a collision-free IK solution
  // (against the scene and the pedestal) for a pre-grasp there: level, 8 cm above the surface
  // at the region's centre, coming along -front or along the horizontal from the shoulder; or
  // from above, 15 cm above the surface.
  std::vector<std::pair<int, FclShape>> arm_geoms;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == 0 || (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0)) {
      continue;
    }
    arm_geoms.emplace_back(g, MakeFclShape(m, g));
  }
  // The arm at configuration q, standing at X_WB, touches neither the scene nor the pedestal.
  auto arm_free = [&](const Transform& X_WB, const VecX& q) {
    UpdateKinematics(*robot, ws, q);
    const fcl::Transform3d X = FclTransform(X_WB);
    fcl::Transform3d X_ped = fcl::Transform3d::Identity();
    X_ped.translation() << X_WB.translation().x(), X_WB.translation().y(), base_z / 2;
    fcl::CollisionRequestd request;
    for (const auto& [g, shape] : arm_geoms) {
      const fcl::Transform3d X_g =
          X * FclTransform(ws.data->geom_xpos + 3 * g, ws.data->geom_xmat + 9 * g);
      for (const PosedShape& sh : scene_shapes) {
        fcl::CollisionResultd result;
        if (fcl::collide(shape.get(), X_g, sh.shape.get(), sh.X, request, result) > 0) return false;
      }
      if (pedestal && robot->BodyMovesWithArm(m->geom_bodyid[g])) {
        fcl::CollisionResultd result;
        if (fcl::collide(shape.get(), X_g, pedestal.get(), X_ped, request, result) > 0) return false;
      }
    }
    return true;
  };
  // A probe is a short motion: the hand 12 cm back along the approach, then (seeded from
  // there) the grasp and the lift 10 cm up, or 5 cm where no grasp has that (a bin's
  // ceiling), as the executor moves after a pick (see collision/follow_up.h); each pose with a
  // free arm. The 12 cm rule out stands where the arm only just reaches the grasp, folded
  // against a joint limit, with no room to move in a bin.
  bool pitched = false;  // the probes include the hand pitched down
  auto reaches = [&](const Transform& X_WB, const Vec3& centre) {
    const Transform X_BW = X_WB.inverse();
    Vec3 from_shoulder = centre - X_WB * shoulder;
    from_shoulder.z() = 0;
    const Vec3 along_front(-front.x(), -front.y(), 0);
    const Vec3 level(centre.x(), centre.y(), centre.z() - kAboveSurface + kFrontProbeHeight);
    std::vector<Transform> grasps = {
        ApproachPose(level, along_front),
        ApproachPose(Vec3(centre.x(), centre.y(), centre.z() - kAboveSurface + kAboveTop),
                     -Vec3::UnitZ())};
    if (from_shoulder.norm() > 1e-6 &&
        from_shoulder.normalized().dot(along_front) < kSameDirection) {
      grasps.push_back(ApproachPose(level, from_shoulder.normalized()));
    }
    if (pitched) {
      const Vec3 down_front =
          std::cos(kPitchedDown) * along_front - std::sin(kPitchedDown) * Vec3::UnitZ();
      grasps.push_back(ApproachPose(level, down_front));
    }
    IkSettings ik;
    ik.restarts = 0;
    // The full lift first at every grasp; the shorter one only when no grasp has it.
    for (const double lift : {kLift, kMinLift}) {
      Rng probe_rng(kReachSeed);
      for (const Transform& X_WG : grasps) {
        Transform X_pre = X_WG;
        X_pre.translation() -= kStraightIn * X_WG.linear().col(2);
        Transform X_lift = X_WG;
        X_lift.translation().z() += lift;
        for (int attempt = 0; attempt < kProbeAttempts; ++attempt) {
          const VecX seed = attempt == 0 ? home : RandomConfiguration(*robot, probe_rng);
          const auto q_pre = SolveIk(*robot, ws, X_BW * X_pre, seed, probe_rng, ik);
          if (!q_pre || !arm_free(X_WB, *q_pre)) continue;
          const auto q_grasp = SolveIk(*robot, ws, X_BW * X_WG, *q_pre, probe_rng, ik);
          if (!q_grasp || !arm_free(X_WB, *q_grasp)) continue;
          const auto q_lift = SolveIk(*robot, ws, X_BW * X_lift, *q_grasp, probe_rng, ik);
          if (q_lift && arm_free(X_WB, *q_lift)) return true;
        }
      }
    }
    return false;
  };
  std::optional<Vec3> place_centre;
  if (!spec.place.surface.empty()) {
    place_centre = Vec3(spec.place.centre.x(), spec.place.centre.y(),
                        spec.surfaces.at(spec.place.surface).z + kAboveSurface);
  }

  // At each shoulder height in turn, the nearest clear stand that reaches for each quarter
  // turn of the base, the home pose facing the target first; the nearest of them wins. The
  // stands on the line along `front` through the target come first, at both heights; then
  // those beside it: an arm whose wrist stands off its shoulder's plane (a UR's) reaches
  // straight into a narrow bin only from a stand off the line. When none passes, all of that
  // again with the probes' hand also pitched down along -front (kPitchedDown).
  Transform X_WB = Transform::Identity();
  Vec3 shoulder_W = Vec3::Zero();
  double yaw = 0, best = std::numeric_limits<double>::infinity(), best_z = 0;
  const Eigen::Vector2d side(-front.y(), front.x());
  const std::vector<std::vector<double>> lateral_passes = {{0.0}, kSideSteps};
  for (const bool pitched_pass : {false, true}) {
    pitched = pitched_pass;
    for (const std::vector<double>& laterals : lateral_passes) {
      for (size_t h = 0; h < shoulder_heights.size() && !std::isfinite(best); ++h) {
        base_z = std::max(0.0, target_surface.z + shoulder_heights[h] - shoulder.z());
        pedestal = base_z > 0 ? std::make_shared<fcl::Boxd>(2 * footprint, 2 * footprint, base_z)
                              : nullptr;
        for (int quarter = 0; quarter < 4; ++quarter) {
          const double turn = std::remainder(facing + quarter * M_PI / 2, 2 * M_PI);
          const Mat3 R = Eigen::AngleAxisd(turn, Vec3::UnitZ()).toRotationMatrix();
          const Vec3 offset = R * shoulder;  // base to shoulder, in the world's axes
          for (double along = kFirstDistance * reach;
               along <= kMaxDistance * reach + 1e-9 && along < best; along += kStep) {
            for (const double lateral : laterals) {
              const double dist = std::hypot(along, lateral);
              if (dist >= best || dist > kMaxDistance * reach + 1e-9) continue;
              const Vec3 s_W(target.x() + front.x() * along + side.x() * lateral,
                             target.y() + front.y() * along + side.y() * lateral,
                             base_z + shoulder.z());
              const Transform X = MakeTransform(
                  Vec3(s_W.x() - offset.x(), s_W.y() - offset.y(), base_z), Quat(R));
              if (clear(X) && reaches(X, target) &&
                  (!place_centre || reaches(X, *place_centre))) {
                best = dist;
                best_z = base_z;
                X_WB = X;
                shoulder_W = s_W;
                yaw = turn;
              }
            }
          }
        }
      }
    }
  }
  base_z = best_z;
  const bool found = std::isfinite(best);
  const std::string who = StrCat("robot '", request.robot, "' (reach ", reach, " m)");
  if (!found) {
    throw InputError(StrCat("scene '", spec.id, "' does not place ", who, ", and no base along its "
                            "front direction between ", kFirstDistance, " and ", kMaxDistance,
                            " of the reach from the target, or up to ", kSideSteps.back(),
                            " m beside that line, keeps the robot at home ", kClearance,
                            " m from the scene and reaches the target and the place region with "
                            "a collision-free arm (the hand level, from above, or pitched ",
                            kPitchedDown * 180 / M_PI, " degrees down); add a placement for it "
                            "under \"robots\" in ",
                            spec.file.string()));
  }
  const double to_target = (target - shoulder_W).norm();
  std::string place_text;
  if (!spec.place.surface.empty()) {
    const Vec3 place(spec.place.centre.x(), spec.place.centre.y(),
                     spec.surfaces.at(spec.place.surface).z + kAboveSurface);
    const double to_place = (place - shoulder_W).norm();
    if (to_place > kMaxDistance * reach) {
      throw InputError(StrCat("scene '", spec.id, "': placed by the rule, ", who, " has the place "
                              "region's centre ", to_place, " m from its shoulder, beyond ",
                              kMaxDistance, " of its reach; add a placement for it under "
                              "\"robots\" in ", spec.file.string()));
    }
    place_text = StrCat(", the place region's ", to_place, " m");
  }

  RobotPlacement placement;
  placement.base = X_WB.translation();
  placement.yaw = yaw;
  placement.pedestal_height = base_z;
  placement.pedestal_half_size = Eigen::Vector2d(footprint, footprint);
  if (notes != nullptr) {
    notes->push_back(StrCat("scene '", spec.id, "' does not place ", who, ": standing at (",
                            placement.base.x(), ", ", placement.base.y(), ", ", placement.base.z(),
                            ") m, yaw ", yaw, " rad, on a pedestal ", base_z,
                            " m high; the target's centre is ", to_target, " m from its shoulder",
                            place_text, " (the placement rule: scenes/README.md)"));
  }
  return placement;
}

}  // namespace

RobotPlacement PlaceRobot(const SceneSpec& spec, const PlacementRequest& request,
                          std::vector<std::string>* notes) {
  // The search runs IK at every candidate stand; a scene is built once per trial, so keep the
  // answer per scene file (as edited), robot, end effector, arm and flange.
  struct Found {
    RobotPlacement placement;
    std::vector<std::string> notes;
  };
  const std::string variant = StrCat(request.robot, "|", request.gripper, "|", request.arm, "|",
                                     request.flange);
  const Found found = CachedPerFile<Found>(spec.file, variant, [&](const std::filesystem::path&) {
    Found f;
    f.placement = FindPlacement(spec, request, &f.notes);
    return f;
  });
  if (notes != nullptr) notes->insert(notes->end(), found.notes.begin(), found.notes.end());
  return found.placement;
}

}  // namespace jist

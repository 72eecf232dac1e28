#include "scene/robot_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "collision/shapes.h"
#include "common/check.h"
#include "common/rng.h"
#include "kinematics/forward.h"
#include "model/catalog.h"
#include "model/compose.h"
#include "model/mujoco_load.h"
#include "model/robot_model.h"

namespace jist {
namespace {

// The rule's constants (robot_placement.h, scenes/README.md).
constexpr int kReachSamples = 500;
constexpr uint64_t kReachSeed = 20180521;
constexpr double kShoulderAboveSurface = 0.25;  // x reach
constexpr double kFirstDistance = 0.35;         // x reach
constexpr double kMaxDistance = 0.85;           // x reach
constexpr double kStep = 0.02;                  // m
constexpr double kClearance = 0.02;             // m
constexpr double kAboveSurface = 0.05;          // m: the target's and the place's centre height
constexpr double kMinPedestalHalfSize = 0.1;    // m

struct PosedShape {
  FclShape shape;
  fcl::Transform3d X;  // in the robot's base frame for the robot, the world for the scene
};

}  // namespace

RobotPlacement PlaceRobot(const SceneSpec& spec, const PlacementRequest& request,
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
  const MjModelPtr scene_model = LoadModelFromXml(ReadTextFile(spec.mjcf), spec.mjcf.string());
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
  const double base_z = std::max(0.0, target.z() - kAboveSurface + kShoulderAboveSurface * reach -
                                          shoulder.z());
  const auto pedestal = base_z > 0 ? std::make_shared<fcl::Boxd>(2 * footprint, 2 * footprint, base_z)
                                   : nullptr;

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

  // The nearest clear stand for each quarter turn of the base, the home pose facing the target
  // first; the nearest of them wins.
  Transform X_WB = Transform::Identity();
  Vec3 shoulder_W = Vec3::Zero();
  double yaw = 0, best = std::numeric_limits<double>::infinity();
  for (int quarter = 0; quarter < 4; ++quarter) {
    const double turn = std::remainder(facing + quarter * M_PI / 2, 2 * M_PI);
    const Mat3 R = Eigen::AngleAxisd(turn, Vec3::UnitZ()).toRotationMatrix();
    const Vec3 offset = R * shoulder;  // base to shoulder, in the world's axes
    for (double dist = kFirstDistance * reach; dist <= kMaxDistance * reach + 1e-9 && dist < best;
         dist += kStep) {
      const Vec3 s_W(target.x() + front.x() * dist, target.y() + front.y() * dist,
                     base_z + shoulder.z());
      const Transform X = MakeTransform(Vec3(s_W.x() - offset.x(), s_W.y() - offset.y(), base_z),
                                        Quat(R));
      if (clear(X)) {
        best = dist;
        X_WB = X;
        shoulder_W = s_W;
        yaw = turn;
      }
    }
  }
  const bool found = std::isfinite(best);
  const std::string who = StrCat("robot '", request.robot, "' (reach ", reach, " m)");
  if (!found) {
    throw InputError(StrCat("scene '", spec.id, "' does not place ", who, ", and no base along its "
                            "front direction within ", kMaxDistance, " of the reach of the target "
                            "keeps the robot ", kClearance, " m from the scene; add a placement "
                            "for it under \"robots\" in ", spec.file.string()));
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

}  // namespace jist

#include "manipulation/problem.h"

#include <cmath>
#include <limits>
#include <optional>

#include "collision/checks.h"
#include "common/check.h"
#include "kinematics/forward.h"
#include "kinematics/steering.h"

namespace jist {
namespace {

Vec3 FirstJointAnchor(const RobotModel& robot, Workspace& ws, const VecX& q) {
  UpdateKinematics(robot, ws, q);
  const double* a = ws.data->xanchor + 3 * robot.joint_ids().front();
  return Vec3(a[0], a[1], a[2]);
}

// The end effector has no grasp of the target at all (a shape too big or too small for it).
struct NoGraspError : InputError {
  using InputError::InputError;
};

// Why the end effector has no grasp of the target at all: what it holds against the object.
std::string NoGraspNote(const ManipulationProblem& p) {
  const GraspGeometry g = GraspGeometryOf(*p.robot);
  const std::string what = StrCat("the ", GripperKindName(KindOf(*p.robot)), " end effector '",
                                  p.robot->gripper_id(), "' has no grasp of the target, a ",
                                  p.scene.target().shape.Describe(), ": ");
  switch (KindOf(*p.robot)) {
    case GripperKind::kParallel:
      return StrCat(what, "its jaws hold a width of ", g.parallel_closed_gap + 0.003, " to ",
                    g.parallel_open_gap - 2 * g.finger_clearance,
                    " m between two faces that face each other");
    case GripperKind::kReflex:
      return StrCat(what, "it holds a width of up to ",
                    g.reflex_power_max_width - 2 * g.finger_clearance, " m");
    case GripperKind::kVacuum:
      return StrCat(what, "its cup needs a face ", g.vacuum_cup_diameter,
                    " m across that is flat under its lip");
  }
  return what;
}

// The end effector can fly from the final pose back to the goal pose: both ends and the
// middle are free.
bool ApproachFree(const CollisionModel& model, CollisionWorkspace& ws, const Transform& X_goal,
                  const Transform& X_final) {
  return GripperPoseFree(model, ws, X_final) && GripperPoseFree(model, ws, X_goal) &&
         GripperPoseFree(model, ws, Interpolate(X_goal, X_final, 0.5));
}

std::vector<GoalPose> PickGoals(const ManipulationProblem& p, const ProblemSettings& settings,
                                CollisionWorkspace& cws, const Vec3& anchor,
                                GoalSetReport& report) {
  std::vector<GoalPose> goals;
  const SceneObject& target = p.scene.target();
  for (const Grasp& grasp : GenerateGrasps(KindOf(*p.robot), target.shape, GraspGeometryOf(*p.robot))) {
    ++report.generated;
    GoalPose goal;
    goal.grasp = grasp;
    goal.X_WG_final = target.X_WO * grasp.X_OG;
    goal.X_WG = BackOff(goal.X_WG_final, settings.pregrasp_distance);
    goal.X_WO_final = target.X_WO;
    if (!ApproachFree(*p.collision, cws, goal.X_WG, goal.X_WG_final)) continue;
    ++report.collision_free;
    if ((goal.X_WG.translation() - anchor).norm() > p.reach) continue;
    ++report.reachable;
    goals.push_back(goal);
  }
  return goals;
}

std::vector<GoalPose> PlaceGoals(const ManipulationProblem& p, const ProblemSettings& settings,
                                 CollisionWorkspace& cws, const Vec3& anchor,
                                 GoalSetReport& report) {
  std::vector<GoalPose> goals;
  const SceneSpec& spec = p.scene.spec;
  const Surface& surface = spec.surfaces.at(spec.place.surface);
  const SceneObject& target = p.scene.target();
  const Transform X_OG = p.X_TO.inverse();
  const int nx = std::max(1, static_cast<int>(2 * spec.place.half_size.x() / settings.placement_spacing) + 1);
  const int ny = std::max(1, static_cast<int>(2 * spec.place.half_size.y() / settings.placement_spacing) + 1);
  // The resting poses: upright (as the object stands), then a mesh's other steady faces down;
  // each with the height of the object's origin above the surface.
  std::vector<std::pair<Mat3, double>> rests = {{Mat3::Identity(), target.shape.half_size.z()}};
  if (target.shape.kind == ShapeKind::kMesh) {
    const std::vector<Mat3>& others = target.shape.mesh->other_rests;
    for (size_t r = 0;
         r < others.size() && static_cast<int>(rests.size()) < settings.placement_rests; ++r) {
      double lowest = std::numeric_limits<double>::infinity();
      for (const Vec3& v : target.shape.mesh->hull.vertices) {
        lowest = std::min(lowest, (others[r] * v).z());
      }
      rests.emplace_back(others[r], -lowest);
    }
  }
  for (size_t r = 0; r < rests.size(); ++r) {
    const auto& [R_rest, height] = rests[r];
    for (int ix = 0; ix < nx; ++ix) {
      for (int iy = 0; iy < ny; ++iy) {
        const Eigen::Vector2d xy =
            spec.place.centre - spec.place.half_size +
            Eigen::Vector2d(nx > 1 ? ix * 2 * spec.place.half_size.x() / (nx - 1) : spec.place.half_size.x(),
                            ny > 1 ? iy * 2 * spec.place.half_size.y() / (ny - 1) : spec.place.half_size.y());
        for (int k = 0; k < settings.placement_yaws; ++k) {
          ++report.generated;
          SceneObject placed = target;
          const double yaw = k * M_PI / settings.placement_yaws;
          const Eigen::AngleAxisd turn(yaw, Vec3::UnitZ());
          // The upright rest keeps the yaw's own quaternion, as boxes and cylinders always had.
          const Quat rotation = r == 0 ? Quat(turn) : Quat(turn.toRotationMatrix() * R_rest);
          placed.X_WO = MakeTransform(Vec3(xy.x(), xy.y(), surface.z + height + 1e-3), rotation);
          // A stable placement: resting on the surface, clear of every other object.
          bool clear = true;
          for (size_t i = 1; clear && i < p.scene.objects.size(); ++i) {
            clear = FootprintGap(placed, p.scene.objects[i]) >= settings.placement_gap;
          }
          if (!clear) continue;
          GoalPose goal;
          goal.grasp = p.held_grasp;
          goal.X_WO_final = placed.X_WO;
          goal.X_WG_final = placed.X_WO * X_OG;
          Transform X_WO_pre = placed.X_WO;
          X_WO_pre.translation().z() += settings.preplace_height;
          goal.X_WG = X_WO_pre * X_OG;
          if (!ApproachFree(*p.collision, cws, goal.X_WG, goal.X_WG_final)) continue;
          ++report.collision_free;
          if ((goal.X_WG.translation() - anchor).norm() > p.reach) continue;
          ++report.reachable;
          goals.push_back(goal);
        }
      }
    }
  }
  return goals;
}

// The post-grasp state of a place: a grasp of the target the arm reaches without collision,
// lifted clear of the support with the object in the hand.
void ChoosePostGraspStart(ManipulationProblem& p, const ProblemSettings& settings) {
  const SceneObject& target = p.scene.target();
  CollisionWorkspace cws(*p.collision);
  Rng rng(settings.seed);
  IkSettings ik;
  ik.restarts = 0;
  const int target_body = mj_name2id(p.robot->mj(), mjOBJ_BODY, "target");
  std::vector<Grasp> grasps;
  const std::vector<Grasp> all =
      GenerateGrasps(KindOf(*p.robot), target.shape, GraspGeometryOf(*p.robot));
  if (all.empty()) throw NoGraspError(StrCat("place task: ", NoGraspNote(p)));
  for (const Grasp& grasp : all) {
    if (GripperPoseFree(*p.collision, cws, target.X_WO * grasp.X_OG)) grasps.push_back(grasp);
  }
  // Rounds of IK over every free grasp, from the start first, then from random
  // configurations, until one grasp is reachable without collision and liftable.
  for (int attempt = 0; attempt < settings.feasibility_attempts; ++attempt) {
    for (const Grasp& grasp : grasps) {
      const Transform X_WG = target.X_WO * grasp.X_OG;
      const VecX seed = attempt == 0 ? p.q_start : RandomConfiguration(*p.robot, rng);
      const auto q_grasp = SolveIk(*p.robot, cws.kin, X_WG, seed, rng, ik);
      if (!q_grasp || !ConfigurationFree(*p.collision, cws, *q_grasp)) continue;
      Transform X_WG_lift = X_WG;
      X_WG_lift.translation().z() += settings.lift_height;
      const auto q_lift = SolveIk(*p.robot, cws.kin, X_WG_lift, *q_grasp, rng, ik);
      if (!q_lift) continue;
      CollisionSetup held;
      held.reference_qpos = p.start_qpos;
      held.attached_body = target_body;
      held.X_TO = grasp.X_OG.inverse();
      const CollisionModel with_object(p.robot, held);
      CollisionWorkspace hws(with_object);
      if (!MotionFree(with_object, hws, *q_grasp, *q_lift, 0.02, false)) continue;
      // Found: write the new start state (arm lifted, object in the hand).
      std::map<std::string, std::vector<double>> start;
      const RobotModel& r = *p.robot;
      for (int i = 0; i < r.num_joints(); ++i) start[r.joint_names()[i]] = {(*q_lift)[i]};
      const Transform X_WO = X_WG_lift * held.X_TO;
      const Quat q(X_WO.linear());
      start["target_free"] = {X_WO.translation().x(), X_WO.translation().y(),
                              X_WO.translation().z(), q.w(), q.x(), q.y(), q.z()};
      p.scene = RebuildWithStart(p.scene, start);
      p.held_grasp = grasp;
      p.X_TO = held.X_TO;
      p.attached_body = target_body;
      return;
    }
  }
  throw InputError(StrCat("place task in scene '", p.scene.spec.id, "' (seed ",
                          p.scene.request.seed, "): no grasp of the target is reachable ",
                          "without collision, so there is no post-grasp start state"));
}

void BindModels(ManipulationProblem& p, int attached_body, const Transform& X_TO) {
  p.robot = RobotModel::FromComposition(p.scene.composed);
  p.start_qpos = p.robot->KeyframeQpos("start");
  p.q_start = p.robot->ArmConfiguration(p.start_qpos);
  CollisionSetup setup;
  setup.reference_qpos = p.start_qpos;
  setup.attached_body = attached_body;
  setup.X_TO = X_TO;
  p.collision = std::make_shared<const CollisionModel>(p.robot, setup);
}

}  // namespace

const char* TaskName(Task task) { return task == Task::kPick ? "pick" : "place"; }

Task ParseTask(const std::string& name) {
  if (name == "pick") return Task::kPick;
  if (name == "place") return Task::kPlace;
  throw InputError(StrCat("task: unknown task '", name, "'; valid tasks: pick, place"));
}

double ArmReach(const RobotModel& robot, Workspace& ws, Rng& rng, int samples) {
  double reach = 0;
  for (int i = 0; i < samples; ++i) {
    const VecX q = RandomConfiguration(robot, rng);
    const Vec3 anchor = FirstJointAnchor(robot, ws, q);
    reach = std::max(reach, (TcpPose(robot, ws).translation() - anchor).norm());
  }
  return reach;
}

namespace {

// Some goal has a collision-free arm configuration (IK from the start and random starts).
std::optional<VecX> FeasibleGoalConfiguration(const ManipulationProblem& p,
                                              const ProblemSettings& settings) {
  CollisionWorkspace cws(*p.collision);
  Rng rng(settings.seed);
  IkSettings ik;
  ik.restarts = 0;
  for (int attempt = 0; attempt < settings.feasibility_attempts; ++attempt) {
    for (const GoalPose& goal : p.goals) {
      const VecX seed = attempt == 0 ? p.q_start : RandomConfiguration(*p.robot, rng);
      const auto q = SolveIk(*p.robot, cws.kin, goal.X_WG, seed, rng, ik);
      if (!q || !ConfigurationFree(*p.collision, cws, *q)) continue;
      const size_t g = &goal - p.goals.data();
      if (g < p.follow_ups.size() &&
          !FollowUpFree(*p.collision, cws, *q, p.follow_ups[g], p.follow_up_ignore_body)) {
        continue;
      }
      return q;
    }
  }
  return std::nullopt;
}

ManipulationProblem MakeProblemOnce(const SceneRequest& request, Task task,
                                    const ProblemSettings& settings) {
  ManipulationProblem p;
  p.task = task;
  p.scene = BuildScene(request);
  BindModels(p, -1, Transform::Identity());
  {
    Workspace ws(*p.robot);
    Rng rng(7);
    p.reach = ArmReach(*p.robot, ws, rng);
  }
  if (task == Task::kPlace) {
    ChoosePostGraspStart(p, settings);
    BindModels(p, p.attached_body, p.X_TO);
  }
  CollisionWorkspace cws(*p.collision);
  const Vec3 anchor = FirstJointAnchor(*p.robot, cws.kin, p.q_start);
  p.goals = task == Task::kPick ? PickGoals(p, settings, cws, anchor, p.report)
                                : PlaceGoals(p, settings, cws, anchor, p.report);
  if (p.report.generated == 0) p.notes.push_back(NoGraspNote(p));
  if (task == Task::kPick && settings.check_follow_up) {
    p.follow_up_ignore_body = mj_name2id(p.robot->mj(), mjOBJ_BODY, "target");
    for (const GoalPose& goal : p.goals) {
      Transform lifted = goal.X_WG_final;
      lifted.translation().z() += settings.follow_up_lift;
      p.follow_ups.push_back({{goal.X_WG_final, lifted}, /*carry_from=*/1,
                              /*last_at_least=*/settings.follow_up_min_lift});
    }
  }
  if (task == Task::kPlace && settings.check_follow_up) {
    // The lowering and, the object let go, the retreat back along the approach axis. The
    // held object is left out of the check: the goal's approach test has already lowered it
    // with the hand clear, and on the retreat it stays behind.
    p.follow_up_ignore_body = p.attached_body;
    for (const GoalPose& goal : p.goals) {
      Transform back = goal.X_WG_final;
      back.translation() -= back.linear().col(2) * settings.follow_up_retreat;
      p.follow_ups.push_back({{goal.X_WG_final, back}});
    }
  }
  return p;
}

}  // namespace

ManipulationProblem MakeProblem(const SceneRequest& request, Task task,
                                const ProblemSettings& settings) {
  SceneRequest draw = request;
  std::string last_error;
  // A scene whose target has one shape keeps it on every draw: when the end effector has no
  // grasp of it, drawing the clutter again cannot help.
  const bool target_fixed = LoadSceneSpec(request.scene, request.seed).target_shapes.size() == 1;
  for (draw.redraw = request.redraw; draw.redraw <= request.redraw + settings.max_redraws;
       ++draw.redraw) {
    ManipulationProblem p;
    try {
      p = MakeProblemOnce(draw, task, settings);
    } catch (const NoGraspError& e) {
      if (target_fixed) throw;
      last_error = e.what();
      continue;
    } catch (const InputError& e) {
      // A place whose clutter leaves no post-grasp start: draw again, report if none works.
      if (task != Task::kPlace || settings.max_redraws == 0) throw;
      last_error = e.what();
      continue;
    }
    p.redraws = draw.redraw - request.redraw;
    if (settings.max_redraws == 0 || (target_fixed && p.report.generated == 0)) return p;
    if (auto q = FeasibleGoalConfiguration(p, settings)) {
      p.q_feasible_goal = *q;
      if (p.redraws > 0) {
        p.notes.push_back(StrCat("the clutter was drawn ", p.redraws + 1, " times: earlier draws "
                                 "left no goal reachable without collision"));
      }
      return p;
    }
    if (draw.redraw == request.redraw + settings.max_redraws) {
      p.notes.push_back(StrCat("no goal has a collision-free IK solution after ",
                               settings.max_redraws + 1, " draws of the clutter"));
      return p;
    }
  }
  throw InputError(last_error);
}

}  // namespace jist

#include "testbed/trial.h"

#include <chrono>
#include <cmath>
#include <fstream>

#include "common/check.h"
#include "common/data_dir.h"
#include "common/files.h"
#include "jist/ee_roadmap.h"
#include "planners/registry.h"
#include "planners/solve.h"
#include "planning/plan_file.h"
#include "testbed/json_number.h"
#include "testbed/recorder.h"
#include "testbed/replay.h"

namespace jist {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

json PoseJson(const Transform& X) {
  double q[4];
  QuatWxyz(X, q);
  return {{"pos", {X.translation().x(), X.translation().y(), X.translation().z()}},
          {"quat", {q[0], q[1], q[2], q[3]}}};
}

}  // namespace

namespace {

// The camera's eye and the unit direction it looks along.
void CameraEye(const CameraSpec& c, Vec3& eye, Vec3& forward) {
  const double az = c.azimuth * M_PI / 180, el = c.elevation * M_PI / 180;
  forward = Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  eye = c.lookat - c.distance * forward;
}

}  // namespace

// The robot counts as in the way: the SDA10F's idle arm or torso before a shelf cell hides
// the grasp as the shelf's back does.
bool TargetHidden(const ManipulationProblem& problem, const CameraSpec& c) {
  const mjModel* m = problem.robot->mj();
  MjDataPtr d(mj_makeData(m));
  mju_copy(d->qpos, problem.start_qpos.data(), m->nq);
  mj_kinematics(m, d.get());
  Vec3 eye, forward;
  CameraEye(c, eye, forward);
  const int target = mj_name2id(m, mjOBJ_BODY, "target");
  if (target < 0) return false;
  const Vec3 p(d->xpos + 3 * target);
  const Vec3 ray = p - eye;
  const mjtByte groups[mjNGROUP] = {1, 1, 1, 0, 0, 0};  // the visible groups
  int geom = -1;
  const double hit = mj_ray(m, d.get(), eye.data(), ray.data(), groups, 1, -1, &geom, nullptr);
  if (geom < 0 || hit < 0 || hit >= 1) return false;
  const int body = m->geom_bodyid[geom];
  for (const SceneObject& object : problem.scene.objects) {
    if (mj_name2id(m, mjOBJ_BODY, object.name.c_str()) == body) return false;
  }
  return true;
}

CameraSpec ScenePresetCameraSpec(const ManipulationProblem& problem) {
  const SceneCamera& c = problem.scene.spec.camera;
  CameraSpec spec;
  spec.lookat = c.lookat;
  spec.distance = c.distance;
  spec.azimuth = c.azimuth;
  spec.elevation = c.elevation;
  return spec;
}

CameraSpec SceneCameraSpec(const ManipulationProblem& problem) {
  const CameraSpec spec = ScenePresetCameraSpec(problem);
  if (!problem.robot || problem.scene.objects.empty()) return spec;
  // A preset that looks at the target through static geometry (e.g. the back of a shelf whose
  // open side faces the robot) or through the robot is mirrored to the robot's side (its
  // viewing direction reflected across the vertical plane through the target square to the
  // robot's approach), then turned toward the approach direction until the target is in view;
  // if the robot stands in every such line (the SDA10F's idle arm and torso before a shelf
  // cell), the same from higher up, over its shoulder.
  if (TargetHidden(problem, spec)) {
    Vec3 toward = problem.scene.target().X_WO.translation() - problem.scene.X_WB.translation();
    toward.z() = 0;
    if (toward.norm() > 1e-6) {
      toward.normalize();
      Vec3 eye, forward;
      CameraEye(spec, eye, forward);
      Vec3 flat(forward.x(), forward.y(), 0);
      flat -= 2 * flat.dot(toward) * toward;
      const double mirrored = std::atan2(flat.y(), flat.x()) * 180 / M_PI;
      const double straight = std::atan2(toward.y(), toward.x()) * 180 / M_PI;
      double turn = std::remainder(straight - mirrored, 360.0);
      for (const double elevation : {spec.elevation, spec.elevation - 20, spec.elevation - 40}) {
        for (int k = 0; k <= 8; ++k) {
          CameraSpec candidate = spec;
          candidate.azimuth = mirrored + turn * k / 8;
          candidate.elevation = elevation;
          if (!TargetHidden(problem, candidate)) return candidate;
        }
      }
    }
  }
  return spec;
}

SceneRequest TrialScene(const TrialRequest& request) {
  SceneRequest scene;
  scene.robot = request.robot;
  scene.gripper = request.gripper;
  scene.arm = request.arm;
  scene.flange = request.flange;
  scene.scene = request.scene;
  scene.seed = request.seed;
  scene.objects = request.objects;
  scene.clearance = request.clearance;
  return scene;
}

void SetTrialScene(TrialRequest& request, const SceneRequest& scene) {
  request.robot = scene.robot;
  request.gripper = scene.gripper;
  request.arm = scene.arm;
  request.flange = scene.flange;
  request.scene = scene.scene;
  request.seed = scene.seed;
  request.objects = scene.objects;
  request.clearance = scene.clearance;
}

ManipulationProblem PrepareTrial(const TrialRequest& request) {
  ProblemSettings settings = request.problem;
  settings.seed = request.seed;
  return MakeProblem(TrialScene(request), request.task, settings);
}

PlanResult PlanTrial(const ManipulationProblem& problem, const TrialRequest& request, Rng& rng,
                     TrialTimings* timings, PathValidation* validation) {
  const PlannerInfo& planner = FindPlanner(request.planner);
  if (!(request.planning_time > 0) && request.iterations == 0) {
    throw InputError(StrCat("planning_time ", request.planning_time,
                            ": give a positive planning time or an iteration cap"));
  }
  if (!std::isfinite(request.planning_time) || request.planning_time < 0) {
    throw InputError(StrCat("planning_time ", request.planning_time, ": must be >= 0 seconds"));
  }
  PlanningProblem planning = MakePlanningProblem(problem);
  auto t0 = Clock::now();
  if (planner.needs_roadmap) {
    if (request.roadmap_vertices < 100 || request.roadmap_vertices > kMaxRoadmapVertices) {
      throw InputError(StrCat("roadmap_vertices ", request.roadmap_vertices, ": must be in 100 .. ",
                              kMaxRoadmapVertices));
    }
    CompositionRequest robot;
    robot.robot = problem.scene.request.robot;
    robot.gripper = problem.scene.request.gripper;
    robot.arm = problem.scene.request.arm;
    robot.flange = problem.scene.request.flange;
    EeRoadmapSettings settings;
    settings.vertices = request.roadmap_vertices;
    planning.roadmap = LoadOrBuildRoadmap(
        robot, settings, request.cache_dir.empty() ? CacheDir() : request.cache_dir,
        request.verbose);
  }
  if (timings != nullptr) timings->roadmap = Since(t0);
  SolveRequest solve{.planner = request.planner,
                     .options = request.planner_options,
                     .time_limit = request.planning_time,
                     .iteration_limit = request.iterations,
                     .first_solution = request.first_solution,
                     .cancel = request.cancel,
                     .progress_iterations = request.progress_iterations};
  t0 = Clock::now();
  PlanResult result = Solve(planning, solve, rng);
  if (timings != nullptr) timings->planning = Since(t0);
  if (validation != nullptr && result.solved()) {
    *validation = ValidatePathWithMujoco(planning, result.path);
  }
  return result;
}

void ExecuteTrial(TrialResult& result) {
  const TrialRequest& request = result.request;
  const auto t0 = Clock::now();
  result.executed = false;
  if (!request.replay.empty()) CheckOutputPath(request.replay, "the replay");
  if (!request.image_sheet.empty()) CheckOutputPath(request.image_sheet, "the contact sheet");
  // The renders' view, worked out only when something is rendered or replayed.
  const bool renders =
      !request.video.empty() || !request.frames_dir.empty() || !request.replay.empty();
  const CameraSpec camera = request.camera ? *request.camera
                            : renders      ? SceneCameraSpec(result.problem)
                                           : CameraSpec{};
  const auto replay_settings = [&] {
    const RobotModel& robot = *result.problem.robot;
    ReplaySettings settings;
    settings.fps = request.fps;  // the video's frame times, when there is a video too
    settings.camera = camera;
    settings.title = StrCat(robot.robot_id(), " + ", robot.gripper_id(), " at the ",
                            result.problem.scene.spec.id, ", seed ", request.seed, ", ",
                            TaskName(result.problem.task), ", planned by ", request.planner);
    return settings;
  };
  if (!result.plan.solved()) {
    result.success = false;
    result.summary = StrCat("failure (plan ", PlanStatusName(result.plan.status), "): ",
                            result.plan.message.empty() ? "no path" : result.plan.message);
    if (!request.replay.empty()) {
      // Nothing moves: the page shows the start, the goals the planner looked for, and why.
      ReplayRecorder replay(result.problem, {}, -1, replay_settings());
      const mjModel* m = result.problem.robot->mj();
      MjDataPtr d(mj_makeData(m));
      mju_copy(d->qpos, result.problem.start_qpos.data(), m->nq);
      mj_kinematics(m, d.get());
      replay.OnFrame(m, d.get(), 0, Phase::kSettle);
      result.replay_bytes = replay.Write(request.replay, TrialJson(result));
    }
    return;
  }
  std::unique_ptr<Recorder> recorder;
  if (!request.video.empty() || !request.frames_dir.empty()) {
    RecorderSettings rs;
    rs.video = request.video;
    rs.frames_dir = request.frames_dir;
    rs.width = request.width;
    rs.height = request.height;
    rs.fps = request.fps;
    rs.camera = camera;
    const RobotModel& robot = *result.problem.robot;
    rs.overlay = {
        {"robot", StrCat(robot.robot_id(), " + ", robot.gripper_id())},
        {"task", StrCat(TaskName(result.problem.task), " at the ", result.problem.scene.spec.id,
                        ", seed ", request.seed)},
        {"planner", request.planner},
        {"planning", StrCat(Fixed(result.timings.planning, 2), " s")},
        {"cost", Fixed(result.plan.cost, 3)},
    };
    recorder = std::make_unique<Recorder>(robot.mj(), rs);
  }
  std::unique_ptr<ReplayRecorder> replay;
  if (!request.replay.empty()) {
    replay = std::make_unique<ReplayRecorder>(result.problem, result.plan.path,
                                              result.plan.goal_index, replay_settings());
  }
  std::unique_ptr<ImageChecker> checker;
  if (request.image_check || !request.image_sheet.empty()) {
    checker = std::make_unique<ImageChecker>(result.problem, result.plan.goal_index,
                                             ImageCheckSettingsFor(request.execution));
  }
  ObserverList observers({recorder.get(), replay.get(), checker.get(), request.observer});
  result.execution = Execute(result.problem, result.plan.path, result.plan.goal_index,
                             request.execution, &observers);
  if (recorder) {
    recorder->Close();
    result.key_frames = recorder->key_frames();
    result.video_frames = recorder->video_frames();
  }
  if (checker) {
    result.image_check = checker->check();
    if (!request.image_sheet.empty()) checker->WriteContactSheet(request.image_sheet);
  }
  result.executed = true;
  result.success = result.execution.success;
  result.summary = result.success
                       ? StrCat("success: ", result.execution.reason)
                       : StrCat("failure (", FailureName(result.execution.failure), ", ",
                                PhaseName(result.execution.failed_phase),
                                "): ", result.execution.reason);
  if (replay) result.replay_bytes = replay->Write(request.replay, TrialJson(result));
  result.timings.execution = Since(t0);
}

TrialResult RunTrial(const TrialRequest& request) {
  const auto t0 = Clock::now();
  TrialResult result;
  result.request = request;
  auto t = Clock::now();
  result.problem = PrepareTrial(request);
  result.timings.scene = Since(t);
  Rng rng(request.seed);
  result.plan = PlanTrial(result.problem, request, rng, &result.timings, &result.validation);
  if (request.execute) {
    ExecuteTrial(result);
  } else {
    result.success = result.plan.solved();
    result.summary = result.success ? "planned (not executed)"
                                    : StrCat("failure (plan ", PlanStatusName(result.plan.status), ")");
  }
  result.timings.total = Since(t0);
  return result;
}

json TrialJson(const TrialResult& r) {
  const TrialRequest& q = r.request;
  const PlanResult& plan = r.plan;
  json doc;
  doc["format"] = "jist-trial/1";
  doc["success"] = r.success;
  doc["summary"] = r.summary;
  json notes = json::array();
  for (const std::string& n : r.problem.scene.notes) notes.push_back(n);
  for (const std::string& n : r.problem.notes) notes.push_back(n);
  doc["notes"] = notes;
  doc["request"] = {{"robot", r.problem.robot ? r.problem.robot->robot_id() : q.robot},
                    {"gripper", r.problem.robot ? r.problem.robot->gripper_id() : q.gripper},
                    {"arm", r.problem.robot ? r.problem.robot->arm() : q.arm},
                    {"scene", r.problem.scene.spec.id},
                    {"seed", q.seed},
                    {"task", TaskName(q.task)},
                    {"planner", q.planner},
                    {"planning_time", q.planning_time},
                    {"iterations", q.iterations},
                    {"roadmap_vertices", q.roadmap_vertices}};
  json history = json::array();
  for (const Improvement& i : plan.history) {
    history.push_back({{"time", i.time}, {"cost", i.cost}, {"iteration", i.iteration}});
  }
  const PlanCounters& c = plan.counters;
  json p = {{"status", PlanStatusName(plan.status)},
            {"message", plan.message},
            {"cost", JsonNumber(plan.cost)},
            {"time_to_first", plan.time_to_first},
            {"waypoints", plan.path.size()},
            {"goal_index", plan.goal_index},
            {"goals", r.problem.goals.size()},
            {"history", history},
            {"counters", PlanCountersJson(c)}};
  if (plan.solved() && plan.goal_index >= 0 &&
      plan.goal_index < static_cast<int>(r.problem.goals.size())) {
    const GoalPose& g = r.problem.goals[plan.goal_index];
    p["grasp"] = {{"kind", g.grasp.kind}, {"preshape", g.grasp.preshape},
                  {"X_WG", PoseJson(g.X_WG)}, {"X_WG_final", PoseJson(g.X_WG_final)}};
    p["validation"] = {{"valid", r.validation.valid},
                       {"reason", r.validation.reason},
                       {"deepest_penetration", r.validation.deepest_penetration},
                       {"goal_position_error", r.validation.goal_position_error},
                       {"goal_rotation_error", r.validation.goal_rotation_error}};
  }
  doc["plan"] = p;
  if (r.executed) {
    const ExecutionReport& e = r.execution;
    json clutter = json::array();
    for (const ObjectMotion& m : e.clutter) {
      clutter.push_back({{"name", m.name}, {"displacement", m.displacement},
                         {"rotation", m.rotation}});
    }
    json phases = json::array();
    for (const PhaseSpan& s : e.phases) {
      phases.push_back({{"phase", PhaseName(s.phase)}, {"start", s.start}, {"end", s.end},
                        {"tracking_error", s.tracking_error}});
    }
    json x = {{"success", e.success},
              {"failure", FailureName(e.failure)},
              {"failed_phase", e.success ? "" : PhaseName(e.failed_phase)},
              {"reason", e.reason},
              {"tracking_error", e.tracking_error},
              {"tracking_rotation_error", e.tracking_rotation_error},
              {"path_deviation", e.path_deviation},
              {"joint_tracking_error", e.joint_tracking_error},
              {"timing_deviation_bound", e.timing_deviation},
              {"transit_duration", e.transit_duration},
              {"peak_velocity_ratio", e.peak_velocity_ratio},
              {"peak_acceleration_ratio", e.peak_acceleration_ratio},
              {"sim_time", e.sim_time},
              {"steps", e.steps},
              {"clutter", clutter},
              {"max_clutter_displacement", e.max_clutter_displacement},
              {"phases", phases},
              {"warnings", e.warnings}};
    if (e.task == Task::kPick) {
      x["lift_height"] = e.lift_height;
      x["lift"] = e.lift;
      x["slip"] = e.slip;
      x["hold_rotation"] = e.hold_rotation;
      x["in_hand"] = e.in_hand;
    } else {
      x["place_position_error"] = e.place_position_error;
      x["place_rotation_error"] = e.place_rotation_error;
      x["place_tilt"] = e.place_tilt;
      x["object_speed"] = e.object_speed;
    }
    doc["execution"] = x;
    if (r.image_check.checked) doc["image_check"] = ImageCheckJson(r.image_check);
  }
  doc["renders"] = {{"video", q.video}, {"video_frames", r.video_frames},
                    {"key_frames", r.key_frames}, {"replay", q.replay}};
  doc["timings"] = {{"scene", r.timings.scene},
                    {"roadmap", r.timings.roadmap},
                    {"planning", r.timings.planning},
                    {"execution", r.timings.execution},
                    {"total", r.timings.total}};
  return doc;
}

void WriteTrialJson(const TrialResult& result, const std::string& path) {
  WriteFileReplacing(path, TrialJson(result).dump(2) + "\n", "the result file");
}

}  // namespace jist

// jist run: scene, plan, execute in MuJoCo physics, verdict, renders.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "benchmark/trial.h"
#include "commands.h"
#include "common/check.h"
#include "common/files.h"
#include "planning/plan_file.h"
#include "testbed/saved_plan.h"
#include "testbed/trial.h"

namespace jist::cli {
namespace {

// --camera NAME (a camera of the model) or AZ,EL[,DIST[,X,Y,Z]] over the scene's default.
CameraSpec ParseCamera(const std::string& text, const CameraSpec& base) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  bool numeric = true;
  while (std::getline(in, item, ',')) {
    try {
      size_t used = 0;
      values.push_back(std::stod(item, &used));
      if (used != item.size()) numeric = false;
    } catch (const std::exception&) {
      numeric = false;
    }
  }
  CameraSpec camera = base;
  if (!numeric) {
    if (text.find(',') != std::string::npos) {
      throw InputError(StrCat("--camera '", text, "': expected a model camera name or "
                              "azimuth,elevation[,distance[,x,y,z]] in degrees and metres"));
    }
    camera.model_camera = text;
    return camera;
  }
  if (values.size() != 2 && values.size() != 3 && values.size() != 6) {
    throw InputError(StrCat("--camera '", text, "': expected 2, 3 or 6 numbers "
                            "(azimuth,elevation[,distance[,x,y,z]]), got ", values.size()));
  }
  camera.azimuth = values[0];
  camera.elevation = values[1];
  if (values.size() >= 3) camera.distance = values[2];
  if (values.size() == 6) camera.lookat = Vec3(values[3], values[4], values[5]);
  return camera;
}

}  // namespace

void PrintTrialSummary(const TrialResult& r) {
  const ManipulationProblem& p = r.problem;
  const std::string arm = p.robot->arm() == "arm" ? "" : " (" + p.robot->arm() + " arm)";
  std::printf("%s + %s%s at the %s, seed %llu, %s: %zu goals\n",
              p.robot->robot_id().c_str(), p.robot->gripper_id().c_str(), arm.c_str(),
              p.scene.spec.id.c_str(), static_cast<unsigned long long>(r.request.seed),
              TaskName(p.task), p.goals.size());
  for (const std::string& note : p.scene.notes) std::printf("  note: %s\n", note.c_str());
  for (const std::string& note : p.notes) std::printf("  note: %s\n", note.c_str());
  const PlanResult& plan = r.plan;
  std::printf("  plan: %s", PlanStatusName(plan.status));
  if (plan.solved()) {
    std::printf(" by %s in %.2f s (first solution %.3f s), cost %.3f, %zu waypoints, %s grasp; "
                "MuJoCo check: %s\n",
                r.request.planner.c_str(), r.timings.planning, plan.time_to_first, plan.cost,
                plan.path.size(), p.goals[plan.goal_index].grasp.kind.c_str(),
                r.validation.valid ? "valid" : r.validation.reason.c_str());
  } else {
    std::printf(" (%s)\n", plan.message.c_str());
  }
  if (r.executed) {
    const ExecutionReport& e = r.execution;
    std::printf("  execution: %.1f s simulated (%.1f s of transit), tracking error %.1f mm / "
                "%.2f deg, %.1f mm from the planned path\n",
                e.sim_time, e.transit_duration, e.tracking_error * 1000,
                e.tracking_rotation_error * 180 / M_PI, e.path_deviation * 1000);
    if (p.task == Task::kPick) {
      std::printf("  target lifted %.1f cm, %s, slip %.1f mm\n", e.lift * 100,
                  e.in_hand ? "in the gripper" : "NOT in the gripper", e.slip * 1000);
    } else {
      std::printf("  object %.1f mm / %.1f deg from the placement, tilt %.1f deg\n",
                  e.place_position_error * 1000, e.place_rotation_error * 180 / M_PI,
                  e.place_tilt * 180 / M_PI);
    }
    std::printf("  clutter pushed: largest %.1f mm", e.max_clutter_displacement * 1000);
    for (const ObjectMotion& m : e.clutter) {
      if (m.displacement > 0.002) std::printf(", %s %.1f mm", m.name.c_str(), m.displacement * 1000);
    }
    std::printf("\n");
  }
  if (r.image_check.checked) {
    std::printf("  image check: %s\n", r.image_check.Summary().c_str());
    std::vector<std::string> moved, unseen;
    for (const ClutterSeen& c : r.image_check.clutter) {
      if (c.moved) moved.push_back(c.name);
      if (!c.visible) unseen.push_back(c.name);
    }
    if (!moved.empty() || !unseen.empty()) {
      std::printf("  the cameras see clutter moved: %s; not visible: %s\n",
                  moved.empty() ? "none" : JoinNames(moved).c_str(),
                  unseen.empty() ? "none" : JoinNames(unseen).c_str());
    }
  }
  if (!r.request.image_sheet.empty() && r.image_check.checked) {
    std::printf("  wrote %s\n", r.request.image_sheet.c_str());
  }
  for (const std::string& f : r.key_frames) std::printf("  wrote %s\n", f.c_str());
  if (r.video_frames > 0) {
    std::printf("  wrote %s (%d frames)\n", r.request.video.c_str(), r.video_frames);
  }
  if (r.replay_bytes > 0) {
    std::printf("  wrote %s (%.1f MB; open it in a browser)\n", r.request.replay.c_str(),
                r.replay_bytes / 1e6);
  }
  std::printf("%s\n", r.summary.c_str());
}


void RegisterRun(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "run", "Scene, plan, execute in MuJoCo physics, verdict: did the pick or place succeed?");
  cmd->footer(
      "Pick: follow the plan to the pre-grasp, approach 2 cm, close, lift 10 cm, hold 2 s;\n"
      "success when the target rose >= 8 cm and stays in the gripper. Place: start with the\n"
      "object in the hand, follow the plan to the pre-placement, lower 5 cm, release, retreat;\n"
      "success when it rests upright within 1 cm and 5 deg of the placement.\n"
      "Exit status: 0 success, 1 failure (not planned, or the execution failed), 2 bad input.");
  auto request = std::make_shared<SceneRequest>();
  auto o = std::make_shared<PlanningOptions>();
  auto video = std::make_shared<std::string>();
  auto frames = std::make_shared<std::string>();
  auto json_path = std::make_shared<std::string>();
  auto replay = std::make_shared<std::string>();
  auto camera = std::make_shared<std::string>();
  auto size = std::make_shared<std::vector<int>>(std::vector<int>{640, 480});
  auto bench_seed = std::make_shared<bool>(false);
  AddSceneOptions(cmd, *request);
  AddPlanningOptions(cmd, *o);
  AddBenchSeedFlag(cmd, *bench_seed,
                   "and the trial's --iterations (its record's) this replays a trial of "
                   "`jist bench --follow-up --execute`");
  cmd->add_option("--render", *video, "Write an MP4 video of the run (H.264, 30 fps)");
  cmd->add_option("--frames", *frames, "Write key-frame PNGs (start, pre-grasp, grasp, lift / "
                                       "release, end) into this directory");
  cmd->add_option("--json", *json_path, "Write every figure of the run as JSON");
  cmd->add_option("--replay", *replay,
                  "Write the run as one self-contained HTML page that plays it in 3-D in a "
                  "browser (offline): the motion, the phases, the planned TCP path, the goals "
                  "and the verdict");
  auto no_image_check = std::make_shared<bool>(false);
  auto image_sheet = std::make_shared<std::string>();
  cmd->add_flag("--no-image-check", *no_image_check,
                "Skip the image verdict (by default the scene's views and the wrist camera are "
                "rendered after the hold or the rest, and the images alone judge the pick or "
                "place beside the physics)");
  cmd->add_option("--image-sheet", *image_sheet,
                  "Write a PNG contact sheet of the image check's camera images: one row per "
                  "image, RGB, depth and mask (target red, gripper blue, robot grey, clutter "
                  "yellow)");
  auto plan_path = std::make_shared<std::string>();
  cmd->add_option("--plan", *plan_path,
                  "Execute this saved plan (jist-plan/1, from `jist plan` or Python) instead of "
                  "planning: its robot, gripper, arm, scene, seed and task replace those options; "
                  "--objects and --clearance must be the ones it was planned with");
  cmd->add_option("--camera", *camera,
                  "Camera: a model camera name, or azimuth,elevation[,distance[,x,y,z]] "
                  "(degrees, metres) replacing the scene's default view");
  cmd->add_option("--size", *size, "Image width and height")->expected(2)->capture_default_str();
  auto trajectory = std::make_shared<TrajectoryOptions>();
  AddTrajectoryOptions(cmd, *trajectory);
  cmd->callback([=] {
    const auto t0 = std::chrono::steady_clock::now();
    if (!json_path->empty()) CheckOutputPath(*json_path, "--json");
    if (!video->empty()) CheckOutputPath(*video, "--render");
    if (!replay->empty()) CheckOutputPath(*replay, "--replay");
    if (!trajectory->file.empty()) CheckOutputPath(trajectory->file, "--trajectory");
    if (!image_sheet->empty()) {
      if (*no_image_check) {
        throw InputError("--image-sheet shows the image check's images: it cannot go with "
                         "--no-image-check");
      }
      CheckOutputPath(*image_sheet, "--image-sheet");
    }
    PlanFile saved;
    if (!plan_path->empty()) {
      saved = ReadPlanFile(*plan_path);
      request->robot = saved.robot;
      request->gripper = saved.gripper;
      request->arm = saved.arm;
      request->flange = saved.flange;
      request->scene = saved.scene_name;
      request->seed = saved.seed;
      o->task = saved.task;
      o->planner = saved.planner;
    }
    TrialRequest r = MakeTrialRequest(*request, *o);
    r.verbose = true;
    r.video = *video;
    r.frames_dir = *frames;
    r.replay = *replay;
    r.image_check = !*no_image_check;
    r.image_sheet = *image_sheet;
    r.width = (*size)[0];
    r.height = (*size)[1];
    if (r.width < 640 || r.height < 480) {
      throw InputError(StrCat("--size ", r.width, " ", r.height, ": at least 640 x 480"));
    }
    TrialResult result;
    result.request = r;
    result.problem = PrepareTrial(r);
    result.timings.scene = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!camera->empty()) {
      result.request.camera = ParseCamera(*camera, SceneCameraSpec(result.problem));
    }
    if (plan_path->empty()) {
      Rng rng(*bench_seed ? bench::PlannerSeed(r.seed, r.planner) : r.seed);
      result.plan = PlanTrial(result.problem, result.request, rng, &result.timings,
                              &result.validation);
    } else {
      UseSavedPlan(result, saved, *plan_path);
    }
    WriteTrajectoryIfAsked(*trajectory, *result.problem.robot, result.plan,
                           result.request.execution.transit);
    ExecuteTrial(result);
    result.timings.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    PrintTrialSummary(result);
    if (!json_path->empty()) {
      WriteTrialJson(result, *json_path);
      std::printf("wrote %s\n", json_path->c_str());
    }
    if (!result.success) throw PlanNotSolved();
  });
}

}  // namespace jist::cli

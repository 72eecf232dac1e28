#include <array>
#include <cstdio>

#include "commands.h"
#include "common/check.h"
#include "manipulation/problem.h"
#include "render/ghosts.h"
#include "render/renderer.h"

namespace jist::cli {
namespace {
// The user set a view direction (both zero means: use the scene's).
bool cmd_has_view(const std::shared_ptr<std::array<double, 3>>& view) {
  return (*view)[0] != 0 || (*view)[1] != 0;
}
}  // namespace

void RegisterGrasps(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "grasps", "Generate the grasps (or placements) of a scene and report the goal set");
  cmd->footer(
      "Grasps are generated per end effector for the target object; a grasp is kept when the\n"
      "free-flying, open end effector is collision-free at the grasp and at the pre-grasp (2 cm\n"
      "back along the approach), and within the arm's reach. --render draws the kept goals as\n"
      "green ghost grippers at their grasp poses.");
  auto request = std::make_shared<SceneRequest>();
  auto task = std::make_shared<std::string>("pick");
  auto render = std::make_shared<std::string>();
  auto size = std::make_shared<std::pair<int, int>>(800, 600);
  auto view = std::make_shared<std::array<double, 3>>(std::array<double, 3>{0, 0, 0.9});
  AddSceneOptions(cmd, *request);
  cmd->add_option("--task", *task, "pick: grasps of the target; place: placements of the held "
                                   "target")->capture_default_str();
  cmd->add_option("--render", *render, "Write a PNG of the scene with the goals as ghosts");
  cmd->add_option("--width", size->first, "PNG width")->capture_default_str();
  cmd->add_option("--height", size->second, "PNG height")->capture_default_str();
  cmd->add_option("--azimuth", (*view)[0], "View azimuth in degrees (default: the scene's)");
  cmd->add_option("--elevation", (*view)[1], "View elevation in degrees (default: the scene's)");
  cmd->add_option("--distance", (*view)[2], "View distance from the target in m")
      ->capture_default_str();
  cmd->callback([=] {
    const ManipulationProblem p = MakeProblem(*request, ParseTask(*task));
    const char* what = p.task == Task::kPick ? "grasps" : "placements";
    std::printf("%s + %s (%s) at the %s, seed %llu, task %s\n", p.robot->robot_id().c_str(),
                p.robot->gripper_id().c_str(), GripperKindName(KindOf(*p.robot)),
                p.scene.spec.id.c_str(), static_cast<unsigned long long>(request->seed),
                TaskName(p.task));
    std::printf("  %s generated:        %d\n", what, p.report.generated);
    std::printf("  collision-free (EE):      %d\n", p.report.collision_free);
    std::printf("  within reach (goal set):  %d\n", p.report.reachable);
    if (p.goals.empty()) std::printf("  the goal set is EMPTY: no %s can be reached\n", what);
    if (render->empty()) return;
    const mjModel* m = p.robot->mj();
    MjDataPtr d(mj_makeData(m));
    mju_copy(d->qpos, p.start_qpos.data(), m->nq);
    mj_forward(m, d.get());
    Renderer renderer(m, size->first, size->second);
    // Close up on the target, from the scene's viewing direction.
    const SceneCamera& c = p.scene.spec.camera;
    const Vec3 focus = p.task == Task::kPick ? p.scene.target().X_WO.translation()
                                             : p.goals.empty() ? c.lookat
                                                               : p.goals.front().X_WO_final.translation();
    const bool custom = cmd_has_view(view);
    renderer.SetCamera(CameraSpec{focus, (*view)[2], custom ? (*view)[0] : c.azimuth,
                                  custom ? (*view)[1] : c.elevation, ""});
    std::vector<Transform> poses;
    for (const GoalPose& g : p.goals) poses.push_back(g.X_WG_final);
    renderer.SetGhosts({GripperGhosts(*p.robot, poses)});
    renderer.SetOverlay({{"goals", StrCat(p.goals.size(), " of ", p.report.generated, " ", what)},
                         {"robot", p.robot->robot_id() + " + " + p.robot->gripper_id()}});
    WritePng(renderer.Render(d.get()), *render);
    std::printf("wrote %s\n", render->c_str());
  });
}

}  // namespace jist::cli

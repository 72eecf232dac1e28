#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>

#include "commands.h"
#include "common/files.h"
#include "common/check.h"
#include "manipulation/problem.h"
#include "scene/scene_builder.h"

namespace jist::cli {

CLI::Validator WholeNumberText(const std::string& name, uint64_t max, const std::string& note) {
  return CLI::Validator(
      [max, note](std::string& text) -> std::string {
        // Checked as text: CLI11 would wrap "-1" into an unsigned and saturate past 2^64.
        const bool digits = !text.empty() && text.size() <= 20 &&
                            text.find_first_not_of("0123456789") == std::string::npos;
        const bool fits = digits && (text.size() < 20 || text <= "18446744073709551615");
        if (fits && std::stoull(text) <= max) return "";
        return StrCat("'", text, "': expected a whole number in 0 .. ", max, note);
      },
      name);
}

const CLI::Validator kSeedText =
    WholeNumberText("SEED", std::numeric_limits<uint64_t>::max(), "");

namespace {

// --clearance in metres, 0 .. kMaxClearance; leaving it out keeps the scene's own.
const CLI::Validator kClearanceText(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (!text.empty() && end == text.c_str() + text.size() && v >= 0 && v <= kMaxClearance) {
        return "";
      }
      return StrCat("'", text, "': expected a gap in 0 .. ", kMaxClearance,
                    " m (leave --clearance out for the scene's own)");
    },
    "M");

}  // namespace

void AddSceneOptions(CLI::App* cmd, SceneRequest& request) {
  cmd->add_option("--robot", request.robot,
                  "Robot: an id of `jist models`, an MJCF or URDF path, or menagerie:FOLDER[/FILE.xml] (MuJoCo Menagerie, from $MENAGERIE_ROOT or the mujoco-menagerie cache)")
      ->capture_default_str();
  cmd->add_option("--gripper", request.gripper, "End effector: an id of `jist models`, an MJCF path, or menagerie:FOLDER[/FILE.xml]")
      ->capture_default_str();
  cmd->add_option("--arm", request.arm,
                  "Planning arm of a dual-arm robot: left|right (default right)");
  cmd->add_option("--flange", request.flange,
                  "Flange site or body of a robot file written for plain MuJoCo (default: its "
                  "attachment_site, else the chain's last link)");
  cmd->add_option("--scene", request.scene,
                  "Scene id (table, table_objects, shelf), path to a scene .json, or a scene "
                  "family: family:bookshelf, family:cubbies, family:deep_shelf, family:cage, "
                  "family:table_overhead (its dimensions drawn by --seed)")
      ->capture_default_str();
  cmd->add_option("--seed", request.seed,
                  "Seed of the clutter generator (and of a scene family's dimensions)")
      ->check(kSeedText)
      ->capture_default_str();
  cmd->add_option("--objects", request.objects,
                  StrCat("Number of clutter objects, 0 .. ", kMaxClutterObjects,
                         " (default: the scene's own, table 12, shelf 4)"))
      ->check(WholeNumberText("N", kMaxClutterObjects,
                              " clutter objects (leave --objects out for the scene's own)"));
  cmd->add_option("--clearance", request.clearance,
                  StrCat("Gap left around the target in m, 0 .. ", kMaxClearance,
                         ", the clutter density (default: the scene's own, table 0.057, shelf "
                         "0.022)"))
      ->check(kClearanceText);
}

void RegisterScene(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "scene", "Write a composed world (robot + end effector + scene + seeded clutter) as one MJCF");
  cmd->footer(
      "The file loads in plain MuJoCo; its keyframe 'start' holds the full initial state and the\n"
      "target object's body is named 'target'. The same seed writes the same file. Clutter is\n"
      "drawn again (deterministically) while it leaves no grasp of the target reachable without\n"
      "collision, so every scene has a collision-free goal configuration.");
  auto request = std::make_shared<SceneRequest>();
  auto out = std::make_shared<std::string>();
  AddSceneOptions(cmd, *request);
  cmd->add_option("--out", *out, "Output MJCF file")->required();
  cmd->callback([request, out] {
    // The scene a pick of this request plans in: the clutter is redrawn while no goal is
    // reachable without collision (the same world `jist plan` and `jist run` use).
    CheckOutputPath(*out, "--out");
    const ManipulationProblem problem = MakeProblem(*request, Task::kPick);
    const Scene& scene = problem.scene;
    WriteFileReplacing(*out, scene.composed.xml, "--out");
    const SceneObject& t = scene.target();
    const std::string arm = scene.composed.arm == "arm" ? "" : " (" + scene.composed.arm + " arm)";
    std::printf("wrote %s: %s + %s%s at the %s, seed %llu\n", out->c_str(),
                scene.composed.robot_id.c_str(), scene.composed.gripper_id.c_str(),
                arm.c_str(), scene.spec.id.c_str(),
                static_cast<unsigned long long>(request->seed));
    std::printf("  target: %s %.0f x %.0f x %.0f mm at (%.3f, %.3f, %.3f)\n", t.label.c_str(),
                2000 * t.shape.half_size.x(), 2000 * t.shape.half_size.y(),
                2000 * t.shape.half_size.z(), t.X_WO.translation().x(), t.X_WO.translation().y(),
                t.X_WO.translation().z());
    std::printf("  clutter: %d objects\n", scene.clutter_placed);
    for (const std::string& note : scene.notes) std::printf("  note: %s\n", note.c_str());
    for (const std::string& note : problem.notes) std::printf("  note: %s\n", note.c_str());
    std::printf("  goals: %zu pre-grasps (%d grasps generated)\n", problem.goals.size(),
                problem.report.generated);
  });
}

}  // namespace jist::cli
